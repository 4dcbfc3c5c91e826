#include "osr/head/head_run.hpp"

namespace osr::head {

std::string HeadRunOptions::validate() const {
  if (!(max_seconds > 0 && max_seconds <= 1e6)) return "max_seconds must be in (0, 1e6]";
  if (max_frames < 0) return "max_frames must be >= 0";
  if (frames_per_sweep < 0) return "frames_per_sweep must be >= 0";
  return sweep.validate();
}

HeadRunReport run_head(SensorHead& head, const HeadRunOptions& options, const FrameDetector& detect,
                       const SweepHandler& on_sweep) {
  require_valid(options, "run_head");
  HeadRunReport report;
  const Duration start = head.now();
  const geometry::MotorAngles home = head.angles();
  auto elapsed_s = [&] { return to_seconds(head.now() - start); };
  try {
    while (true) {
      if (elapsed_s() >= options.max_seconds) {
        report.stopped_by = "max_seconds";
        break;
      }
      if (options.max_frames > 0 && report.frames >= options.max_frames) {
        report.stopped_by = "max_frames";
        break;
      }
      const StereoFrame frame = head.grab_stereo();
      if (detect)
        for (const RunDetection& d : detect(frame, report.frames)) report.detections.push_back(d);
      ++report.frames;
      if (options.frames_per_sweep > 0 && report.frames % options.frames_per_sweep == 0) {
        const lrf::RawTiltScan sweep = tilt_scan(head, options.sweep);
        report.scans += static_cast<int>(sweep.lines.size());
        ++report.tilt_scans;
        if (on_sweep) on_sweep(sweep);
        head.move_to(home);  // back to where the cameras looked (a fault here keeps the sweep)
      }
    }
  } catch (const EndOfInput& e) {
    report.stopped_by = "end of input (" + std::string(e.what()) + ")";
  } catch (const HardwareFault& e) {
    report.faults.push_back({e.source(), e.what(), false});
    report.stopped_by = e.what();
  }
  return report;
}

}  // namespace osr::head
