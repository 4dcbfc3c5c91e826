#pragma once
// `osr track --json`: {"frames": [{"index", "state", "id", "box": [x, y, w, h] | null, "ms"}]}.

#include <nlohmann/json.hpp>
#include <vector>

#include "osr/vision/track_loop.hpp"

namespace osr::eval {

struct TimedLoopFrame {
  vision::LoopFrame frame;
  double ms = 0;  // time the loop spent on it (detector included)
};

nlohmann::json to_json(const vision::LoopFrame& frame, double ms);
nlohmann::json to_json(const std::vector<TimedLoopFrame>& frames);

}  // namespace osr::eval
