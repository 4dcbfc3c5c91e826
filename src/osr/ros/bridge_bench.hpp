#pragma once
// `osr bench ros`: what the bridge costs at the head's rates and what loopback delivers. A
// rosmaster of our own, a subscriber in a child process (roscpp would hand messages within one
// process over without serialising them), and this process converting osr values into
// messages and publishing them: URG lines at 10/s, both cameras at 30 frames/s, a tilt-scan
// cloud each second. No ROS header: C++20 code includes it.

#include <string>
#include <vector>

namespace osr::ros {

struct BridgeBenchOptions {
  double seconds = 5.0;        // the head-rate phase
  double burst_seconds = 2.0;  // clouds back to back
  int cloud_lines = 100;       // rows of the tilt-scan cloud (682 steps each)
  int image_width = 640, image_height = 480;
  std::string validate() const;
};

struct TopicFigures {
  std::string topic;
  double message_bytes = 0;  // serialised size
  double rate_hz = 0;        // the rate published at
  int sent = 0, received = 0;
  double latency_median_ms = 0, latency_p95_ms = 0;  // publish → subscriber callback
};

struct BridgeBenchResult {
  std::vector<TopicFigures> topics;    // scan, cloud, left image, right image
  double cpu_percent_of_one_core = 0;  // this process (conversion + roscpp's threads) / wall
  double wall_seconds = 0;
  double cloud_convert_ms = 0, image_convert_ms = 0;  // median, osr value → message
  double burst_mb_per_s = 0;  // PointCloud2 MB/s received when published back to back
  int burst_sent = 0, burst_received = 0;
};

// Throws osr::Error when rosmaster is missing or the subscriber does not connect. `work_dir`
// holds the master's log and ROS_HOME.
BridgeBenchResult bench_bridge(const BridgeBenchOptions& options, const std::string& work_dir);

}  // namespace osr::ros
