#pragma once
// The `osr bench` harness: times named cases after a warm-up over several runs and reports
// them in the one JSON shape of DESIGN.md, so results compare across versions and machines:
// {"what", "machine": {"cpus", "threads"}, "cases": [{"name", "median_ms", "min_ms",
// "max_ms", "runs"}], "ratios": {"a/b": median_a / median_b}}.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace osr::eval {

struct BenchOptions {
  int warmup_runs = 1;     // untimed runs before timing
  int runs = 7;            // timed runs per case
  double max_seconds = 5;  // stop adding runs to a case after this long (at least 3 runs)
};

struct BenchCase {
  std::string name;
  std::vector<double> times_ms;  // one per timed run
  double median_ms() const;
  double min_ms() const;
  double max_ms() const;
};

class BenchReport {
 public:
  BenchReport(std::string what, BenchOptions options = {});

  // Runs `body` warm-up + timed times; returns the case's median in ms.
  double time_case(const std::string& name, const std::function<void()>& body);
  // ratios["numerator/denominator"] = median(numerator) / median(denominator).
  void add_ratio(const std::string& numerator, const std::string& denominator);
  // Extra figures beside the timings (throughput, F1, …) under "figures".
  void add_figure(const std::string& name, double value) { figures_[name] = value; }

  const std::vector<BenchCase>& cases() const { return cases_; }
  nlohmann::json to_json() const;
  // A plain table for people: name, median, min, max, runs; then the ratios.
  std::string to_text() const;

 private:
  const BenchCase* find(const std::string& name) const;

  std::string what_;
  BenchOptions options_;
  std::vector<BenchCase> cases_;
  std::vector<std::pair<std::string, double>> ratios_;
  nlohmann::json figures_ = nlohmann::json::object();
};

}  // namespace osr::eval
