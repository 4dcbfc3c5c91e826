#include "osr/eval/bench_report.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "osr/core/error.hpp"

namespace osr::eval {

namespace {
std::vector<double> sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

double BenchCase::median_ms() const {
  const auto s = sorted(times_ms);
  if (s.empty()) return 0.0;
  const std::size_t n = s.size();
  return n % 2 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

double BenchCase::min_ms() const {
  return times_ms.empty() ? 0.0 : *std::min_element(times_ms.begin(), times_ms.end());
}

double BenchCase::max_ms() const {
  return times_ms.empty() ? 0.0 : *std::max_element(times_ms.begin(), times_ms.end());
}

BenchReport::BenchReport(std::string what, BenchOptions options)
    : what_(std::move(what)), options_(options) {}

double BenchReport::time_case(const std::string& name, const std::function<void()>& body) {
  using Clock = std::chrono::steady_clock;
  for (int i = 0; i < options_.warmup_runs; ++i) body();
  BenchCase c{name, {}};
  const auto start = Clock::now();
  for (int i = 0; i < options_.runs; ++i) {
    const auto t0 = Clock::now();
    body();
    const auto t1 = Clock::now();
    c.times_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    const double elapsed = std::chrono::duration<double>(t1 - start).count();
    if (i >= 2 && elapsed > options_.max_seconds) break;
  }
  cases_.push_back(c);
  return cases_.back().median_ms();
}

const BenchCase* BenchReport::find(const std::string& name) const {
  for (const auto& c : cases_)
    if (c.name == name) return &c;
  return nullptr;
}

void BenchReport::add_ratio(const std::string& numerator, const std::string& denominator) {
  const BenchCase* a = find(numerator);
  const BenchCase* b = find(denominator);
  OSR_CHECK(a && b, "bench ratio of unknown case " + numerator + "/" + denominator);
  ratios_.emplace_back(numerator + "/" + denominator, a->median_ms() / b->median_ms());
}

nlohmann::json BenchReport::to_json() const {
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : cases_) {
    cases.push_back({{"name", c.name},
                     {"median_ms", c.median_ms()},
                     {"min_ms", c.min_ms()},
                     {"max_ms", c.max_ms()},
                     {"runs", c.times_ms.size()}});
  }
  nlohmann::json ratios = nlohmann::json::object();
  for (const auto& [name, value] : ratios_) ratios[name] = value;
  const unsigned cpus = std::thread::hardware_concurrency();
  nlohmann::json out = {{"what", what_},
                        {"machine", {{"cpus", cpus}, {"threads", 1}}},
                        {"cases", cases},
                        {"ratios", ratios}};
  if (!figures_.empty()) out["figures"] = figures_;
  return out;
}

std::string BenchReport::to_text() const {
  std::string out = "osr bench " + what_ + "\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-28s %11s %11s %11s %5s\n", "case", "median ms", "min ms",
                "max ms", "runs");
  out += line;
  for (const auto& c : cases_) {
    std::snprintf(line, sizeof line, "  %-28s %11.3f %11.3f %11.3f %5zu\n", c.name.c_str(),
                  c.median_ms(), c.min_ms(), c.max_ms(), c.times_ms.size());
    out += line;
  }
  for (const auto& [name, value] : ratios_) {
    std::snprintf(line, sizeof line, "  ratio %-34s %10.3f\n", name.c_str(), value);
    out += line;
  }
  for (const auto& [name, value] : figures_.items()) {
    std::snprintf(line, sizeof line, "  %-40s %s\n", name.c_str(), value.dump().c_str());
    out += line;
  }
  return out;
}

}  // namespace osr::eval
