// osr bench scan: eval::bench_scan (PSF and RHT floor extraction at 20k/100k/400k points) with
// PCL's RANSAC plane segmentation as the baseline when built with -DOSR_BUILD_PCL_BENCH=ON.

#include <cstdio>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "commands.hpp"
#include "osr/eval/scan_bench.hpp"
#ifdef OSR_HAVE_PCL
#include "pcl_ransac.hpp"
#endif

namespace osr::tools {
namespace {

struct BenchScanOptions {
  bool json = false;
  int runs = 21;  // sub-millisecond cases: more runs keep the median steady
};

void run(const BenchScanOptions& o) {
  eval::FloorBaseline baseline, normals_baseline;
#ifdef OSR_HAVE_PCL
  normals_baseline = [](const PointGrid& grid, double distance) {
    auto ransac = std::make_shared<const PclRansacBaseline>(grid);
    return std::function<std::vector<std::size_t>()>(
        [ransac, distance] { return ransac->segment_with_normals(distance, 20); });
  };
  baseline = [](const PointGrid& grid, double distance) {
    auto ransac = std::make_shared<const PclRansacBaseline>(grid);
    return std::function<std::vector<std::size_t>()>(
        [ransac, distance] { return ransac->segment(distance); });
  };
#endif
  const eval::BenchReport report = eval::bench_scan(o.runs, baseline, normals_baseline);
  if (o.json) {
    nlohmann::json j = report.to_json();
    j["note"] = eval::kScanBenchNote;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s\n  note: %s\n", report.to_text().c_str(), eval::kScanBenchNote);
  }
}

}  // namespace

void add_bench_scan_command(CLI::App& bench) {
  auto o = std::make_shared<BenchScanOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "scan", "PSF and RHT floor extraction at 20k/100k/400k points beside PCL's RANSAC");
  cmd->add_option("--runs", o->runs, "timed runs per case")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
