#include "osr/eval/track_json.hpp"

namespace osr::eval {

nlohmann::json to_json(const vision::LoopFrame& f, double ms) {
  nlohmann::json j = {{"index", f.index},
                      {"state", vision::to_string(f.state)},
                      {"id", f.id >= 0 ? nlohmann::json(f.id) : nlohmann::json(nullptr)},
                      {"box", nullptr},
                      {"ms", ms}};
  if (f.box) j["box"] = {f.box->x, f.box->y, f.box->width, f.box->height};
  if (f.loss != vision::LossReason::kNone) j["loss"] = vision::to_string(f.loss);
  return j;
}

nlohmann::json to_json(const std::vector<TimedLoopFrame>& frames) {
  nlohmann::json list = nlohmann::json::array();
  for (const TimedLoopFrame& f : frames) list.push_back(to_json(f.frame, f.ms));
  return {{"frames", list}};
}

}  // namespace osr::eval
