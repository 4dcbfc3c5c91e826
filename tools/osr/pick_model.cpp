#include "pick_model.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "osr/eval/detect_cascade.hpp"
#include "osr/io/cascade_model_file.hpp"

namespace osr::tools {

PickModel pick_model(const std::string& path, const std::string& cache) {
  PickModel m;
  if (!path.empty()) {
    m.model = io::read_cascade_model(path);
    m.name = path;
    return m;
  }
  if (std::filesystem::exists(cache)) {
    m.model = io::read_cascade_model(cache);
    m.name = cache + " (" + m.model.trained_on + ")";
    return m;
  }
  std::fprintf(stderr,
               "training the cascade verifier on simulator seeds 1-40 (once; cached in %s)\n",
               cache.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  eval::CascadeTrainingOptions t;
  t.scenes = 40;
  t.first_seed = 1;
  t.verifier.classifier = "rtrees";  // the forest alone, as the pick cycle was measured with
  t.verifier.trees = 60;
  t.verifier.max_depth = 12;
  // No box refiner: on the tuning streets 2–6 it collected 35 of 40 (λ 0.1) and 32 of 40
  // (λ 0.001, the street model's: 2 000 samples of 40 scenes are too few for it) against 36
  // without (docs/pipeline.md).
  t.refine = false;
  const std::filesystem::path dir = std::filesystem::path(cache).parent_path();
  t.cache_dir = (dir / "street").string();
  m.model = eval::train_cascade_on_scenes(t).model;
  if (!dir.empty()) std::filesystem::create_directories(dir);
  io::write_cascade_model(m.model, cache);
  m.train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  m.trained_now = true;
  m.name = cache + " (" + m.model.trained_on + ", trained now)";
  return m;
}

void add_pick_options(CLI::App* cmd, std::string& model, std::string& lrf_search) {
  cmd->add_option(
      "--model", model,
      std::string("cascade model (default: ") + kPickModelCache + ", trained there once)");
  cmd->add_option("--lrf-search", lrf_search,
                  "the LRF in the search: off, empty_round (sweep every view once more when the "
                  "camera found nothing in any and the drives on are used up) or every_view "
                  "(sweep each view the camera finds nothing in)")
      ->check(CLI::IsMember({"off", "empty_round", "every_view"}))
      ->capture_default_str();
}

}  // namespace osr::tools
