#pragma once
// --worn and --rough-ground: how the simulated street looks beyond its seed (sim::SceneOptions'
// worn_share and rough_ground), for every command that renders street scenes.

#include <CLI/CLI.hpp>
#include <string>

namespace osr::tools {

// `scope` starts each help line (e.g. "cascade: "), `note` ends it (e.g. where else it applies).
inline void add_street_look_options(CLI::App& cmd, double& worn_share, bool& rough_ground,
                                    const std::string& scope, const std::string& note = "") {
  cmd.add_option("--worn", worn_share,
                 scope +
                     "share of the street's litter worn like the real photos' (crushed, dented, "
                     "dirty, label torn, cap lost; 0 = as new)" +
                     note)
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_flag("--rough-ground", rough_ground,
               scope +
                   "half the streets (by the seed) get soil or gravel with grass instead of "
                   "paving" +
                   note);
}

}  // namespace osr::tools
