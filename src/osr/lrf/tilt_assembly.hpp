#pragma once
// Tilt scan → organised point grid (ALGORITHMS.md §5.4, chapter Eq. 4): row j is LRF scan j,
// column i its value i; every return is mapped into Σr with H^r_l(α, β, γ) of the moment
// that step was measured. Holes (URG error codes < DMIN, values above DMAX) stay in place as
// NaN. Labels are left empty.

#include <vector>

#include "osr/core/point_grid.hpp"
#include "osr/core/urg_parameters.hpp"
#include "osr/geometry/head_kinematics.hpp"
#include "osr/lrf/raw_tilt_scan.hpp"
#include "osr/lrf/scan.hpp"

namespace osr::lrf {

// The head angles during one LRF scan, rad.
struct ScanPose {
  double pan = 0.0;         // α
  double tilt_start = 0.0;  // β at the scan's first value
  double tilt_end = 0.0;    // β at its last value (= tilt_start when the head stood still)
  double roll = 0.0;        // γ
  // When not empty: β of every value (size = scan.size()), overriding the interpolation.
  std::vector<double> tilt_per_value;
  static ScanPose fixed(double pan, double tilt, double roll) {
    return {pan, tilt, tilt, roll, {}};
  }
};

// The grid of a recorded tilt scan (scan_raw.txt): width = steps(), height = lines.size().
// Each step's β is interpolated between the line's tilt_start and tilt_end (RawTiltScan::
// tilt_at). `urg` gives DMIN/DMAX and the step angles. A line whose ranges do not hold
// steps() values is left all holes.
PointGrid assemble_tilt_scan(const RawTiltScan& raw, const geometry::HeadKinematics& head,
                             const UrgParameters& urg);

// The grid of decoded scans and their poses (poses.size() must equal scans.size(); scans of
// a different size than scans[0] are left all holes). Width = scans[0].size(). `urg` gives
// the step angles (ARES, AFRT); each scan's own DMIN/DMAX decide the holes. A clustered value
// sits at the centre of its cluster.
PointGrid assemble_tilt_scan(const std::vector<Scan>& scans, const std::vector<ScanPose>& poses,
                             const geometry::HeadKinematics& head, const UrgParameters& urg);

// Collects scans one by one while the head tilts (the pipeline's form of the above).
class TiltAssembler {
 public:
  TiltAssembler(geometry::HeadKinematics head, UrgParameters urg)
      : head_(std::move(head)), urg_(std::move(urg)) {}
  void add(Scan scan, ScanPose pose) {
    scans_.push_back(std::move(scan));
    poses_.push_back(std::move(pose));
  }
  std::size_t rows() const { return scans_.size(); }
  PointGrid grid() const { return assemble_tilt_scan(scans_, poses_, head_, urg_); }
  void clear() {
    scans_.clear();
    poses_.clear();
  }

 private:
  geometry::HeadKinematics head_;
  UrgParameters urg_;
  std::vector<Scan> scans_;
  std::vector<ScanPose> poses_;
};

}  // namespace osr::lrf
