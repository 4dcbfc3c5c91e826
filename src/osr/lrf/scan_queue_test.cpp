#include "osr/lrf/scan_queue.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace osr::lrf {
namespace {

Scan scan_at(std::uint32_t t) {
  Scan s;
  s.device_time_ms = t;
  return s;
}

TEST(ScanQueueTest, KeepsOrderAndDropsTheOldestWhenFull) {
  ScanQueue q(3);
  for (std::uint32_t t = 0; t < 5; ++t) q.push(scan_at(t));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.dropped(), 2u);
  for (std::uint32_t t = 2; t < 5; ++t)
    EXPECT_EQ(q.pop(std::chrono::milliseconds(0))->device_time_ms, t);
  EXPECT_FALSE(q.pop(std::chrono::milliseconds(1)));
}

TEST(ScanQueueTest, HandsScansAcrossThreadsAndCloseWakesTheConsumer) {
  ScanQueue q(100);
  std::thread producer([&] {
    for (std::uint32_t t = 0; t < 50; ++t) q.push(scan_at(t));
  });
  std::uint32_t expected = 0;
  while (expected < 50) {
    const std::optional<Scan> s = q.pop(std::chrono::seconds(5));
    ASSERT_TRUE(s);
    EXPECT_EQ(s->device_time_ms, expected++);
  }
  producer.join();
  std::thread closer([&] { q.close(); });
  EXPECT_FALSE(q.pop(std::chrono::seconds(5)));  // returns at close(), not after 5 s
  closer.join();
  q.push(scan_at(99));
  EXPECT_EQ(q.size(), 0u);
}

}  // namespace
}  // namespace osr::lrf
