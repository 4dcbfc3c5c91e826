#include "osr/ros/bridge_bench.hpp"

#include <ros/ros.h>
#include <signal.h>
#include <std_msgs/Bool.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include "osr/core/error.hpp"
#include "osr/ros/local_master.hpp"
#include "osr/ros/message_memory.hpp"
#include "osr/ros/ros_messages.hpp"

namespace osr::ros {
namespace {

using Clock = std::chrono::steady_clock;

const char* const kTopics[] = {"/bench/scan", "/bench/cloud", "/bench/left", "/bench/right"};
const char* const kBurst = "/bench/burst";
const char* const kDone = "/bench/done";

double cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1) + 0.5)];
}

// The child: subscribes to every bench topic, notes publish → callback latency per message,
// and at /bench/done writes "topic latency_ms" lines (burst: "burst count") to `fd`.
[[noreturn]] void run_subscriber(int fd) {
  int argc = 0;
  ::ros::init(argc, nullptr, "osr_bench_subscriber", ::ros::init_options::NoSigintHandler);
  ::ros::NodeHandle nh;
  std::map<std::string, std::vector<double>> latencies;
  int burst = 0;
  std::vector<::ros::Subscriber> subs;
  const auto note = [&latencies](const std::string& topic, const ::ros::Time& stamp) {
    latencies[topic].push_back((::ros::Time::now() - stamp).toSec() * 1e3);
  };
  subs.push_back(nh.subscribe<sensor_msgs::LaserScan>(
      kTopics[0], 100, [&](const auto& m) { note(kTopics[0], m->header.stamp); }));
  subs.push_back(nh.subscribe<sensor_msgs::PointCloud2>(
      kTopics[1], 100, [&](const auto& m) { note(kTopics[1], m->header.stamp); }));
  subs.push_back(nh.subscribe<sensor_msgs::Image>(
      kTopics[2], 100, [&](const auto& m) { note(kTopics[2], m->header.stamp); }));
  subs.push_back(nh.subscribe<sensor_msgs::Image>(
      kTopics[3], 100, [&](const auto& m) { note(kTopics[3], m->header.stamp); }));
  subs.push_back(nh.subscribe<sensor_msgs::PointCloud2>(
      kBurst, 100, [&burst](const sensor_msgs::PointCloud2::ConstPtr&) { ++burst; }));
  subs.push_back(nh.subscribe<std_msgs::Bool>(
      kDone, 1, [&burst](const std_msgs::Bool::ConstPtr&) { ::ros::shutdown(); }));
  const auto end = Clock::now() + std::chrono::seconds(120);
  while (::ros::ok() && Clock::now() < end) {
    ::ros::spinOnce();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  std::ostringstream report;
  for (const auto& [topic, ms] : latencies)
    for (double v : ms) report << topic << ' ' << v << '\n';
  report << "burst " << burst << '\n';
  const std::string text = report.str();
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  ::_exit(0);
}

PointGrid bench_grid(int lines) {
  PointGrid grid(682, lines);
  grid.labels.assign(grid.size(), 1);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  for (auto& p : grid.points) p = Eigen::Vector3f(u(rng) + 2.0f, u(rng), 0.1f * u(rng));
  return grid;
}

template <typename M>
std::uint32_t serialised_size(const M& m) {
  return ::ros::serialization::serializationLength(m);
}

}  // namespace

std::string BridgeBenchOptions::validate() const {
  if (!(seconds > 0) || !(burst_seconds > 0)) return "seconds and burst_seconds must be > 0";
  if (cloud_lines < 1) return "cloud_lines must be >= 1";
  if (image_width < 1 || image_height < 1) return "the image size must be positive";
  return {};
}

BridgeBenchResult bench_bridge(const BridgeBenchOptions& o, const std::string& work_dir) {
  require_valid(o, "bench_bridge");
  keep_message_memory();
  LocalMaster master(work_dir);
  int fds[2];
  if (::pipe(fds) != 0) throw Error("bench_bridge: cannot create a pipe");
  const pid_t child = ::fork();
  if (child < 0) throw Error("bench_bridge: cannot fork the subscriber");
  if (child == 0) {
    ::close(fds[0]);
    run_subscriber(fds[1]);
  }
  ::close(fds[1]);

  int argc = 0;
  ::ros::init(argc, nullptr, "osr_bench_publisher", ::ros::init_options::NoSigintHandler);
  BridgeBenchResult r;
  {
    ::ros::NodeHandle nh;
    ::ros::Publisher scan = nh.advertise<sensor_msgs::LaserScan>(kTopics[0], 20);
    ::ros::Publisher cloud = nh.advertise<sensor_msgs::PointCloud2>(kTopics[1], 5);
    ::ros::Publisher left = nh.advertise<sensor_msgs::Image>(kTopics[2], 10);
    ::ros::Publisher right = nh.advertise<sensor_msgs::Image>(kTopics[3], 10);
    ::ros::Publisher burst = nh.advertise<sensor_msgs::PointCloud2>(kBurst, 5);
    ::ros::Publisher done = nh.advertise<std_msgs::Bool>(kDone, 1, true);
    const auto connect_end = Clock::now() + std::chrono::seconds(30);
    const auto connected = [&] {
      return scan.getNumSubscribers() && cloud.getNumSubscribers() && left.getNumSubscribers() &&
             right.getNumSubscribers() && burst.getNumSubscribers();
    };
    while (!connected() && Clock::now() < connect_end)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!connected()) {
      ::kill(child, SIGKILL);
      wait_process(child, 5);
      throw Error("bench_bridge: the subscriber did not connect within 30 s");
    }

    const UrgParameters urg;
    lrf::RawScanLine line;
    line.ranges_mm.assign(682, 1500);
    const PointGrid grid = bench_grid(o.cloud_lines);
    cv::Mat image(o.image_height, o.image_width, CV_8UC3);
    cv::randu(image, 0, 255);

    // Head rates: one URG line per 100 ms, a frame pair per 1/30 s, a cloud per second.
    std::vector<double> cloud_ms, image_ms;
    int sent[4] = {0, 0, 0, 0};
    double bytes[4] = {0, 0, 0, 0};
    const auto t0 = Clock::now();
    const double cpu0 = cpu_seconds();
    double next_scan = 0, next_frame = 0, next_cloud = 0;
    for (;;) {
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      if (t >= o.seconds) break;
      if (t >= next_scan) {
        const auto m = to_laser_scan(line, urg.first_step, urg, "lrf", ::ros::Time::now());
        bytes[0] = serialised_size(m);
        scan.publish(m);
        ++sent[0];
        next_scan += 0.1;
      }
      if (t >= next_frame) {
        const auto c0 = Clock::now();
        auto l = to_image(image, "camera_left", {});
        auto rr = to_image(image, "camera_right", {});
        image_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - c0).count() /
                           2);
        l.header.stamp = rr.header.stamp = ::ros::Time::now();
        bytes[2] = serialised_size(l);
        bytes[3] = serialised_size(rr);
        left.publish(l);
        right.publish(rr);
        ++sent[2];
        ++sent[3];
        next_frame += 1.0 / 30;
      }
      if (t >= next_cloud) {
        const auto c0 = Clock::now();
        auto m = to_point_cloud(grid, "robot", {});
        cloud_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - c0).count());
        m.header.stamp = ::ros::Time::now();
        bytes[1] = serialised_size(m);
        cloud.publish(m);
        ++sent[1];
        next_cloud += 1.0;
      }
      // Sleep to the next message due: the cost measured is the bridge's, not a polling loop's.
      const double next = std::min({next_scan, next_frame, next_cloud, o.seconds});
      std::this_thread::sleep_until(
          t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(next)));
    }
    r.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    r.cpu_percent_of_one_core = 100.0 * (cpu_seconds() - cpu0) / r.wall_seconds;
    r.cloud_convert_ms = percentile(cloud_ms, 0.5);
    r.image_convert_ms = percentile(image_ms, 0.5);

    // Throughput: clouds back to back (the publisher's queue drops what loopback cannot take).
    const auto cloud_message = to_point_cloud(grid, "robot", ::ros::Time::now());
    const auto b0 = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - b0).count() < o.burst_seconds) {
      burst.publish(cloud_message);
      ++r.burst_sent;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the queue drain
    std_msgs::Bool stop;
    stop.data = true;
    done.publish(stop);

    std::string text;
    char buffer[4096];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, n);
    ::close(fds[0]);
    wait_process(child, 10);

    std::map<std::string, std::vector<double>> latencies;
    std::istringstream in(text);
    std::string topic;
    double value = 0;
    while (in >> topic >> value) {
      if (topic == "burst")
        r.burst_received = static_cast<int>(value);
      else
        latencies[topic].push_back(value);
    }
    const double rates[4] = {10, 1, 30, 30};
    for (int k = 0; k < 4; ++k) {
      TopicFigures f;
      f.topic = kTopics[k];
      f.message_bytes = bytes[k];
      f.rate_hz = rates[k];
      f.sent = sent[k];
      const std::vector<double>& ms = latencies[kTopics[k]];
      f.received = static_cast<int>(ms.size());
      f.latency_median_ms = percentile(ms, 0.5);
      f.latency_p95_ms = percentile(ms, 0.95);
      r.topics.push_back(f);
    }
    const double burst_seconds =
        std::chrono::duration<double>(Clock::now() - b0).count();  // includes the drain
    r.burst_mb_per_s = r.burst_received * serialised_size(cloud_message) / 1e6 / burst_seconds;
  }
  ::ros::shutdown();
  return r;
}

}  // namespace osr::ros
