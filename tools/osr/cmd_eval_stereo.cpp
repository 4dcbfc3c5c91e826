// osr eval stereo: Birchfield–Tomasi beside OpenCV's matchers on Tsukuba and simulated pairs,
// and the target centre's error against distance (issue 13; docs/stereo.md).

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "osr/eval/stereo_eval.hpp"

namespace osr::tools {
namespace {

struct EvalStereoCmd {
  std::string data = "../shared/data/stereo/tsukuba";  // beside the repository
  int seeds = 12;
  int first_seed = 1000;  // held out; below 1000 for tuning
  int threads = 2;
  bool json = false;
};

void run(const EvalStereoCmd& o) {
  eval::StereoEvalOptions e;
  e.tsukuba_dir = o.data;
  e.threads = o.threads;
  for (int s = 0; s < o.seeds; ++s)
    e.target_seeds.push_back(static_cast<std::uint64_t>(o.first_seed + s));
  const eval::StereoEvalResult r = eval::evaluate_stereo(e);
  if (o.json)
    std::printf("%s\n", eval::to_json(r).dump(2).c_str());
  else
    std::printf("%s", eval::to_text(r).c_str());
}

}  // namespace

void add_eval_stereo_command(CLI::App& eval) {
  auto o = std::make_shared<EvalStereoCmd>();
  CLI::App* cmd = eval.add_subcommand(
      "stereo", "Birchfield-Tomasi vs OpenCV BM/SGBM (Tsukuba, simulated pairs) and target depth");
  cmd->add_option("--data", o->data, "the Tsukuba folder")->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "simulated target scenes")
      ->check(CLI::Range(1, 200))
      ->capture_default_str();
  cmd->add_option("--first-seed", o->first_seed,
                  "the first target scene (>= 1000 held out; tune below 1000)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "matcher threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
