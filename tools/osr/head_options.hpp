#pragma once
// Options shared by the subcommands that need the head: --config and the motor angles.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "osr/geometry/head_geometry.hpp"

namespace osr::tools {

struct HeadOptions {
  std::string config;              // empty: the embedded default head
  std::vector<double> angles_deg;  // α, β, γ in degrees, or empty
  std::vector<long long> pulses;   // pan, tilt, roll pulse counts, or empty

  void add_to(CLI::App& command);
  geometry::HeadGeometry load_head() const;
  geometry::MotorAngles angles(const geometry::HeadGeometry& head) const;
  std::string config_name() const;
};

}  // namespace osr::tools
