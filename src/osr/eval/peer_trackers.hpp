#pragma once
// The track loop and its peers, OpenCV contrib's CSRT and KCF, run over the same frames from
// the same first box and scored alike (track_scoring.hpp). The peers follow the OTB/VOT
// re-initialisation protocol: when one fails (update() says so, or its box no longer overlaps
// the visible target) it is re-initialised from the truth on the next frame the target is
// visible; that frame reports no box.

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "osr/eval/track_scoring.hpp"
#include "osr/vision/track_loop.hpp"

namespace osr::eval {

// One frame of a sequence with the target's truth.
struct TruthFrame {
  const cv::Mat& bgr;               // CV_8UC3
  std::optional<cv::Rect2d> truth;  // the target's box
  bool visible = false;             // whether it is seen enough to be tracked
};

enum class Peer { kCsrt, kKcf };
const char* to_string(Peer peer);  // "opencv_csrt", "opencv_kcf"
// What the peers' protocol is, for a person.
const char* peer_protocol();

// A tracker run over one sequence frame by frame, started on the first visible frame's truth.
class SequenceRunner {
 public:
  virtual ~SequenceRunner() = default;
  virtual ScoredFrame step(const TruthFrame& frame) = 0;
};

// A peer under the re-initialisation protocol.
std::unique_ptr<SequenceRunner> make_peer_runner(Peer peer);
// A fresh loop (never re-initialised from the truth).
std::unique_ptr<SequenceRunner> make_loop_runner(const vision::BoxDetector& detector,
                                                 const vision::TrackLoopOptions& options);

}  // namespace osr::eval
