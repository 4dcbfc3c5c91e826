#pragma once
// Emulator ranges from the simulator's URG-04LX model (sim::simulate_scan_line) in one of its
// scenes, seen by the head standing at fixed angles: the emulated device then answers with the
// ranges of the simulated street, pedestrians walking through it.

#include <cstdint>

#include "osr/geometry/head_kinematics.hpp"
#include "osr/sim/lrf_simulator.hpp"
#include "osr/sim/scene.hpp"
#include "osr/urg_emulator/range_source.hpp"

namespace osr::urg_emulator {

class SimulatedSceneSource final : public RangeSource {
 public:
  // The robot stands at the scene's origin (world_from_robot = identity); `angles` are the
  // head's (rad). Scan k's noise comes from a generator seeded by (seed, k).
  SimulatedSceneSource(sim::Scene scene, geometry::HeadKinematics head,
                       geometry::MotorAngles angles, sim::UrgErrorModel model = {},
                       std::uint64_t seed = 1);
  void measure(const UrgParameters& urg, std::uint64_t scan_index, double time_s,
               std::vector<std::uint16_t>& out) override;

 private:
  sim::Scene scene_;
  geometry::HeadKinematics head_;
  geometry::MotorAngles angles_;
  sim::UrgErrorModel model_;
  std::uint64_t seed_;
};

}  // namespace osr::urg_emulator
