// Every plugin of this tree, registered by name (the names used in model files).
#pragma once

#include "torsion/plugin.hpp"

namespace torsion {

// nsga2 (Pareto search), ceres (refinement); further plugins add one line in the .cpp.
void RegisterAllPlugins(PluginRegistry& registry);

// A registry with every plugin in it.
const PluginRegistry& Plugins();

}  // namespace torsion
