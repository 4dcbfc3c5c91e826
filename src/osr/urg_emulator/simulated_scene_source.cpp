#include "osr/urg_emulator/simulated_scene_source.hpp"

#include <random>

#include "osr/core/error.hpp"

namespace osr::urg_emulator {

SimulatedSceneSource::SimulatedSceneSource(sim::Scene scene, geometry::HeadKinematics head,
                                           geometry::MotorAngles angles, sim::UrgErrorModel model,
                                           std::uint64_t seed)
    : scene_(std::move(scene)),
      head_(std::move(head)),
      angles_(angles),
      model_(std::move(model)),
      seed_(seed) {
  require_valid(model_, "SimulatedSceneSource");
  require_valid(head_, "SimulatedSceneSource: head");
}

void SimulatedSceneSource::measure(const UrgParameters& urg, std::uint64_t scan_index,
                                   double time_s, std::vector<std::uint16_t>& out) {
  sim::ScanPose pose;
  pose.start = angles_;
  pose.tilt_end = angles_.beta;
  pose.time_s = time_s;
  std::mt19937_64 rng(seed_ * 0x9E3779B97F4A7C15ULL + scan_index);
  const sim::SimulatedScanLine line =
      sim::simulate_scan_line(scene_, head_, urg, model_, pose, rng);
  out.assign(kLastStep + 1, 19);  // outside AMIN..AMAX: "step cannot be measured" [INF]
  for (std::size_t k = 0; k < line.line.ranges_mm.size(); ++k) {
    const std::size_t step = static_cast<std::size_t>(urg.first_step) + k;
    if (step < out.size()) out[step] = line.line.ranges_mm[k];
  }
}

}  // namespace osr::urg_emulator
