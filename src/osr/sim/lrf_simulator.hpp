#pragma once
// The URG-04LX as the simulated street sees it (ALGORITHMS.md §2, §5): one beam per step
// 44…725 of 1024 per turn, each step measured at its own time within the 100 ms scan, ranges
// as integer mm, with the sensor's error sources — range noise (±10 mm below 1 m, 1 % beyond),
// more noise in sunlight, black spots (URG error codes < 20) at object edges and at grazing
// incidence, mixed returns across depth jumps, clear PET that lets the beam through or returns
// it weakly, and runs of repeated values as real URG-04LX scans show.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"
#include "osr/core/urg_parameters.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/lrf/raw_tilt_scan.hpp"
#include "osr/sim/scene.hpp"

namespace osr::sim {

struct UrgErrorModel {
  double accuracy_near_m = 0.010;       // m, vendor accuracy bound below 1 m (±10 mm)
  double accuracy_far_fraction = 0.01;  // vendor accuracy bound beyond 1 m, share of range (1 %)
  double sigma_per_accuracy = 0.5;      // Gaussian σ as a share of that bound (bound = 2σ)
  double sunlight_noise_gain = 0.5;     // σ × (1 + gain) on sunlit surfaces (sunny scenes)
  double beam_half_width_steps = 0.4;   // beam footprint: sub-beams at ± this many steps
  double edge_jump_m = 0.04;  // m, a range spread within the footprint above this is a depth edge
  double edge_black_spot_probability = 0.45;  // an edge step returns an error code (black spot)
  double mixed_pixel_probability =
      0.4;                    // an edge step that returns gives a range between the surfaces
  double grazing_cos = 0.10;  // |cos incidence| below this returns too weakly (code 1/2)
  double pet_pass_probability = 0.35;  // a beam on clear PET passes to what lies behind
  double pet_weak_probability = 0.25;  // a beam on clear PET returns too weakly (code 1)
  double pet_range_bias_m = 0.006;     // m, PET returns come from inside the wall: longer
  double repeat_probability = 0.30;    // a step repeats the previous step's value (real
                                       // URG-04LX data: 30 % of valid values equal their
                                       // predecessor)
  double repeat_max_jump_m = 0.03;     // m, only where the surface is that continuous
  int pose_interval_steps = 16;        // pedestrians are re-posed every this many steps

  // Every error source off: exact ranges rounded to integer mm.
  static UrgErrorModel noise_free();
  // σ of the range noise at range r (m), without the sunlight factor.
  double sigma(double range_m) const;
  std::string validate() const;
};

// Why a step reports what it reports (bit flags of StepTruth::flags).
enum StepFlag : std::uint8_t {
  kStepEdge = 1,       // a depth edge within the beam footprint
  kStepBlackSpot = 2,  // an error code was reported (edge, grazing, weak PET)
  kStepMixed = 4,      // a mixed return between two surfaces
  kStepPetPass = 8,    // the beam passed through clear PET
  kStepRepeated = 16,  // the previous step's value was repeated
  kStepSunlit = 32,    // the surface was in direct sun (more noise)
  kStepNoReturn = 64,  // nothing within range: code 0
  kStepWeak = 128,     // too weak a return: grazing incidence or clear PET (code 1/2)
};

// The truth of one step of a simulated scan.
struct StepTruth {
  float true_range_m = 0.0f;  // exact range of the surface the reported value belongs to; 0 if none
  std::uint32_t label = kLabelNone;  // what the beam hit (0 for holes and mixed returns)
  std::uint8_t flags = 0;            // StepFlag bits
};

struct SimulatedScanLine {
  lrf::RawScanLine line;         // as the URG reports it (and the head's angles)
  std::vector<StepTruth> truth;  // one per step
};

// Everything one scan line needs besides the world.
struct ScanPose {
  geometry::Transform world_from_robot = geometry::Transform::Identity();
  geometry::MotorAngles start;  // head angles at the first step
  double tilt_end = 0.0;        // β at the last step (= start.beta when standing still)
  double time_s = 0.0;          // time of the first step
};

// Simulates one scan of steps urg.first_step..urg.last_step. Poses the scene's pedestrians at
// the steps' times (they stay at the last). Randomness from `rng`.
SimulatedScanLine simulate_scan_line(Scene& scene, const geometry::HeadKinematics& kinematics,
                                     const UrgParameters& urg, const UrgErrorModel& model,
                                     const ScanPose& pose, std::mt19937_64& rng);

// The labelled point grid (Σr) of a tilt scan: lrf::assemble_tilt_scan (each valid range
// mapped with the β of its own step, Eq. 4; holes NaN) with each point's truth label (0 for
// holes). `truth[j]` belongs to raw.lines[j].
PointGrid truth_point_grid(const lrf::RawTiltScan& raw,
                           const std::vector<std::vector<StepTruth>>& truth,
                           const geometry::HeadKinematics& kinematics, const UrgParameters& urg);

}  // namespace osr::sim
