#include "head_options.hpp"


#include "osr/core/units.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/head_config.hpp"

namespace osr::tools {

void HeadOptions::add_to(CLI::App& command) {
  command.add_option("--config", config, "sensor head YAML (default: the embedded default head)");
  auto* angles = command
                     .add_option("--angles", angles_deg,
                                 "motor angles pan,tilt,roll in degrees (default 0,0,0)")
                     ->delimiter(',')
                     ->expected(3);
  command.add_option("--pulses", pulses, "motor pulse counts pan,tilt,roll (instead of --angles)")
      ->delimiter(',')
      ->expected(3)
      ->excludes(angles);
}

geometry::HeadGeometry HeadOptions::load_head() const {
  return config.empty() ? io::default_head_geometry() : io::load_head_config(config);
}

std::string HeadOptions::config_name() const {
  return config.empty() ? io::kEmbeddedHeadConfigName : config;
}

geometry::MotorAngles HeadOptions::angles(const geometry::HeadGeometry& head) const {
  geometry::MotorAngles a;
  if (!pulses.empty()) {
    a = head.kinematics.angles_from_pulses({pulses[0], pulses[1], pulses[2]});
  } else if (!angles_deg.empty()) {
    a = {angles_deg[0] * kDeg, angles_deg[1] * kDeg, angles_deg[2] * kDeg};
  }
  if (!head.kinematics.within_limits(a))
    throw CLI::ValidationError("--angles/--pulses", "beyond the motor limits of " + config_name());
  return a;
}

}  // namespace osr::tools
