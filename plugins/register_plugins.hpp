// Every plugin of this tree, registered by name (the names used in model files).
#pragma once

#include "torsion/plugin.hpp"

namespace torsion {

// nsga2 (Pareto search), slsqp, cobyla and ceres (refinement), mdrm and sobol (sensitivity);
// a further plugin adds one line in the .cpp.
void RegisterAllPlugins(PluginRegistry& registry);

// A registry with every plugin in it.
const PluginRegistry& Plugins();

}  // namespace torsion
