#include "register_plugins.hpp"

#include "ceres_refine/ceres_refine.hpp"
#include "mdrm/mdrm.hpp"
#include "nsga2/nsga2.hpp"
#include "sobol/sobol.hpp"

namespace torsion {

void RegisterAllPlugins(PluginRegistry& registry) {
  RegisterNsga2(registry);
  RegisterCeresRefine(registry);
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
