#include "register_plugins.hpp"

#include "mdrm/mdrm.hpp"
#include "nsga2/nsga2.hpp"
#include "refine/ceres_refine.hpp"
#include "refine/nlopt_refine.hpp"
#include "sobol/sobol.hpp"

namespace torsion {

void RegisterAllPlugins(PluginRegistry& registry) {
  RegisterNsga2(registry);
  RegisterCeresRefine(registry);
  RegisterNloptRefine(registry);
  RegisterMdrm(registry);
  RegisterSobol(registry);
}

const PluginRegistry& Plugins() {
  static const PluginRegistry registry = [] {
    PluginRegistry r;
    RegisterAllPlugins(r);
    return r;
  }();
  return registry;
}

}  // namespace torsion
