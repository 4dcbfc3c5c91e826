// osr bench ros: the ROS 1 bridge at the head's rates on loopback (src/osr/ros/bridge_bench.hpp):
// latency and sizes per topic, this process's CPU share, conversion times, burst throughput.

#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "osr/ros/bridge_bench.hpp"

namespace osr::tools {
namespace {

struct BenchRosOptions {
  ros::BridgeBenchOptions bench;
  bool json = false;
};

void run(const BenchRosOptions& o) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("osr_bench_ros_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const ros::BridgeBenchResult r = ros::bench_bridge(o.bench, dir.string());
  std::error_code ec;
  fs::remove_all(dir, ec);
  // The goal: the head's rates on under 10 % of one core.
  const double goal_percent = 10.0;
  nlohmann::json j = {{"what", "ros"},
                      {"wall_seconds", r.wall_seconds},
                      {"cpu_percent_of_one_core", r.cpu_percent_of_one_core},
                      {"goal_cpu_percent", goal_percent},
                      {"meets_goal", r.cpu_percent_of_one_core < goal_percent},
                      {"cloud_convert_ms", r.cloud_convert_ms},
                      {"image_convert_ms", r.image_convert_ms},
                      {"burst_mb_per_s", r.burst_mb_per_s},
                      {"burst_sent", r.burst_sent},
                      {"burst_received", r.burst_received}};
  for (const ros::TopicFigures& t : r.topics)
    j["topics"].push_back({{"topic", t.topic},
                           {"message_bytes", t.message_bytes},
                           {"rate_hz", t.rate_hz},
                           {"sent", t.sent},
                           {"received", t.received},
                           {"latency_median_ms", t.latency_median_ms},
                           {"latency_p95_ms", t.latency_p95_ms}});
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("osr bench ros: %.1f s at the head's rates on loopback\n", r.wall_seconds);
  std::printf("  %-14s %10s %7s %6s %9s %12s %10s\n", "topic", "bytes", "rate", "sent", "received",
              "latency med", "p95");
  for (const ros::TopicFigures& t : r.topics)
    std::printf("  %-14s %10.0f %5.0f/s %6d %9d %9.2f ms %7.2f ms\n", t.topic.c_str(),
                t.message_bytes, t.rate_hz, t.sent, t.received, t.latency_median_ms,
                t.latency_p95_ms);
  std::printf("  CPU of the publishing process: %.1f %% of one core (goal < %.0f %%)\n",
              r.cpu_percent_of_one_core, goal_percent);
  std::printf("  conversion: cloud %.2f ms, image %.2f ms; burst %.0f MB/s (%d of %d clouds)\n",
              r.cloud_convert_ms, r.image_convert_ms, r.burst_mb_per_s, r.burst_received,
              r.burst_sent);
}

}  // namespace

void add_bench_ros_command(CLI::App& bench) {
  auto o = std::make_shared<BenchRosOptions>();
  CLI::App* cmd = bench.add_subcommand("ros", "The ROS 1 bridge at the head's rates on loopback");
  cmd->add_option("--seconds", o->bench.seconds, "length of the head-rate phase")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
