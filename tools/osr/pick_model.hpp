#pragma once
// The cascade model of `osr demo`, `osr eval pick` and `osr bench pipeline`: a given file, or
// the one cached at `cache` (trained there on the first run: simulator seeds 1–40, 60 trees of
// depth 12, about 20 s on two cores; the scenes it renders are kept beside it).

#include <CLI/CLI.hpp>
#include <string>

#include "osr/vision/litter_cascade.hpp"

namespace osr::tools {

inline constexpr const char* kPickModelCache = "build/cache/pick_cascade.osr";

struct PickModel {
  vision::LitterCascadeModel model;
  std::string name;  // for the report: the file, and how it was made
  bool trained_now = false;
  double train_s = 0.0;
};

// Throws io::InputError when `path` is given and cannot be read.
PickModel pick_model(const std::string& path, const std::string& cache = kPickModelCache);

// The options `osr demo` and `osr eval pick` share: --model and --lrf-search.
void add_pick_options(CLI::App* cmd, std::string& model, std::string& lrf_search);

}  // namespace osr::tools
