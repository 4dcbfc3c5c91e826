#pragma once
// What `osr run` runs on a sensor head (hardware, emulated or simulated): today detection on
// every left image and tilt sweeps between frames (head::run_head); the pipeline replaces
// this one function once it lands. The report's JSON is `osr run --json`'s.

#include <nlohmann/json.hpp>
#include <optional>

#include "osr/head/head_run.hpp"
#include "osr/vision/eigen_model.hpp"

namespace osr::eval {

struct HeadRunRequest {
  head::HeadRunOptions run;
  std::optional<vision::EigenModel> model;  // detection on the left images when given
};

head::HeadRunReport run_on_head(head::SensorHead& head, const HeadRunRequest& request);

// {"frames", "scans", "tilt_scans", "faults": [{"source", "detail", "recovered"}],
//  "detections": [{"frame", "box": [x, y, w, h]}], "stopped_by"}
nlohmann::json to_json(const head::HeadRunReport& report);

}  // namespace osr::eval
