// Plots by gnuplot, drawn in the background. RenderPlot writes DIR/NAME.gp at once and queues
// its PNG; one worker thread renders the queue in order (what has queued up by one gnuplot
// process) while the program computes on, so no study waits for gnuplot. app::Main waits for the
// queue before the program exits.
#pragma once

#include <string>

namespace torsion::app {

// Writes DIR/NAME.gp (a PNG terminal, the output NAME.png, then `body`) and queues its
// rendering; the PNG appears atomically (NAME.png.part, then a rename). The script stays so
// users can restyle and re-run it. If gnuplot is missing or fails: a warning on stderr, and the
// data files are there anyway.
void RenderPlot(const std::string& dir, const std::string& name, const std::string& body);

// Blocks until every queued plot is rendered (or has failed).
void WaitForPlots();

// The colour of curve k of a figure (gnuplot "lc rgb '#rrggbb'"): twelve that tell apart (the
// Tableau set, then the dark ones of the "Paired" set), so a legend of up to twelve curves has no
// two alike; after that they repeat.
std::string CurveColour(int k);

}  // namespace torsion::app
