#include "osr/urg_emulator/urg_protocol.hpp"

#include <gtest/gtest.h>

#include "osr/lrf/scip_codec.hpp"

namespace osr::urg_emulator {
namespace {

namespace scip = lrf::scip;

// Range of step s = 1000 + s mm, except a few error codes, and scan k adds k mm.
class RampSource final : public RangeSource {
 public:
  void measure(const UrgParameters&, std::uint64_t scan_index, double,
               std::vector<std::uint16_t>& out) override {
    out.resize(kLastStep + 1);
    for (int s = 0; s <= kLastStep; ++s)
      out[static_cast<std::size_t>(s)] = static_cast<std::uint16_t>(1000 + s + scan_index);
    out[100] = 7;  // a lone error code
    out[200] = 0;  // a cluster of only error codes: 200, 201
    out[201] = 6;
  }
};

scip::Frame one_frame(const std::string& bytes) {
  scip::FrameParser parser;
  parser.feed(bytes);
  std::optional<scip::FrameParser::Event> e = parser.next();
  EXPECT_TRUE(e && e->is_frame) << bytes;
  EXPECT_FALSE(parser.next()) << "more than one frame in " << bytes;
  return e ? e->frame : scip::Frame{};
}

class UrgProtocolTest : public ::testing::Test {
 protected:
  RampSource ramp_;
  UrgProtocol urg_{UrgParameters{}, UrgIdentity{}, ramp_};
};

TEST_F(UrgProtocolTest, AnswersVvPpIiAsAUrg04lx) {
  const scip::KeyValueResult vv = scip::decode_key_values(one_frame(urg_.handle("VV", 0)));
  ASSERT_TRUE(vv.ok()) << vv.detail;
  EXPECT_EQ(vv.values.at("PROD"), "SOKUIKI Sensor URG-04LX-UG01(Simple-URG)");
  EXPECT_EQ(vv.values.at("PROT"), "SCIP 2.0");
  const scip::KeyValueResult pp = scip::decode_key_values(one_frame(urg_.handle("PP", 0)));
  ASSERT_TRUE(pp.ok());
  UrgParameters p;
  ASSERT_EQ(scip::parameters_from_pp(pp.values, p), scip::DecodeError::kNone);
  EXPECT_EQ(p.first_step, 44);
  EXPECT_EQ(p.last_step, 725);
  EXPECT_EQ(p.front_step, 384);
  EXPECT_EQ(p.max_range_mm, 5600);
  // The real device's PP text, byte for byte (S-p21 lines with their sums).
  EXPECT_NE(urg_.handle("PP", 0).find("\nDMAX:5600;_\nARES:1024;\\\nAMIN:44;7\nAMAX:725;o\n"
                                      "AFRT:384;6\nSCAN:600;e\n\n"),
            std::string::npos);
  const scip::KeyValueResult ii = scip::decode_key_values(one_frame(urg_.handle("II", 0)));
  ASSERT_TRUE(ii.ok());
  EXPECT_EQ(ii.values.at("LASR"), "OFF");
  EXPECT_EQ(urg_.handle("SCIP2.0", 0), "SCIP2.0\n0Ee\n\n");
  EXPECT_EQ(urg_.handle("XY", 0), "XY\n0Ee\n\n");
  EXPECT_EQ(urg_.handle("", 0), "");
}

TEST_F(UrgProtocolTest, LaserCommandsAndSingleScans) {
  EXPECT_EQ(urg_.handle("GD0044072501", 0), "GD0044072501\n10Q\n\n");  // laser off
  EXPECT_EQ(urg_.handle("BM", 0), "BM\n00P\n\n");
  EXPECT_EQ(urg_.handle("BM", 0), "BM\n02R\n\n");
  scip::ScanRequest r;
  r.cluster = 2;
  // GD waits for the mirror's next scan (at 1.5 s, on the 100 ms rhythm since power-up) and
  // answers when the mirror has passed step 725: 726/1024 of a turn later.
  EXPECT_EQ(urg_.handle(scip::gd_command(r), 1.5), "");
  EXPECT_NEAR(urg_.next_due_s(), 1.5 + 0.1 * 726 / 1024, 1e-9);
  EXPECT_TRUE(urg_.due_frames(1.56).empty());
  const std::vector<SentScan> sent = urg_.due_frames(1.58);
  ASSERT_EQ(sent.size(), 1u);
  const std::string reply = sent[0].bytes;
  const scip::ScanDecodeResult d = scip::decode_scan_frame(one_frame(reply), r, false, {});
  ASSERT_TRUE(d.ok()) << d.detail;
  ASSERT_EQ(d.scan.size(), 341u);
  EXPECT_EQ(d.scan.ranges_mm[0], 1044);   // min of steps 44, 45
  EXPECT_EQ(d.scan.ranges_mm[28], 1101);  // steps 100 (code 7), 101: the valid one
  EXPECT_EQ(d.scan.ranges_mm[78], 0);     // steps 200, 201: both codes → the first's
  EXPECT_EQ(d.scan.device_time_ms, 1500u);
  // Between two scans it waits for the next: asked at 1.52 s, it is the scan of 1.6 s.
  EXPECT_EQ(urg_.handle(scip::gd_command(r), 1.52), "");
  const std::vector<SentScan> next = urg_.due_frames(1.7);
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].timestamp_ms, 1600u);
  EXPECT_EQ(urg_.handle("QT", 2), "QT\n00P\n\n");
  EXPECT_FALSE(urg_.laser_on());
  EXPECT_EQ(urg_.handle("GD0044072501", 2), "GD0044072501\n10Q\n\n");
  urg_.handle("BM", 2);
  EXPECT_EQ(urg_.handle("GD0044080001", 2), "GD0044080001\n04T\n\n");  // past step 768
  EXPECT_EQ(urg_.handle("GD0725004401", 2), "GD0725004401\n05U\n\n");
  EXPECT_EQ(urg_.handle("GD00440725", 2), "GD00440725\n0Cc\n\n");
}

TEST_F(UrgProtocolTest, FiniteMdCountsDownAndSwitchesOff) {
  EXPECT_EQ(urg_.handle("MD0044072501003;t1", 0.0), "MD0044072501003;t1\n00P\n\n");
  EXPECT_TRUE(urg_.laser_on());
  EXPECT_DOUBLE_EQ(urg_.next_due_s(), 0.1);
  EXPECT_TRUE(urg_.due_frames(0.05).empty());
  const std::vector<SentScan> frames = urg_.due_frames(1.0);
  ASSERT_EQ(frames.size(), 3u);
  const char* echoes[] = {"MD0044072501002;t1", "MD0044072501001;t1", "MD0044072501000;t1"};
  scip::ScanRequest r;
  r.scans = 3;
  r.tag = "t1";
  for (int k = 0; k < 3; ++k) {
    const scip::Frame f = one_frame(frames[k].bytes);
    EXPECT_EQ(f.echo, echoes[k]);
    int remaining = -1;
    const scip::ScanDecodeResult d = scip::decode_scan_frame(f, r, true, {}, &remaining);
    ASSERT_TRUE(d.ok()) << d.detail;
    EXPECT_EQ(remaining, 2 - k);
    EXPECT_EQ(d.scan.device_time_ms, static_cast<std::uint32_t>(100 * (k + 1)));
    EXPECT_EQ(d.scan.ranges_mm, frames[k].values);
    EXPECT_EQ(d.scan.ranges_mm[0], 1044 + frames[k].scan_index);
  }
  EXPECT_FALSE(urg_.streaming());
  EXPECT_FALSE(urg_.laser_on());
}

TEST_F(UrgProtocolTest, UnlimitedMdWithIntervalUntilQt) {
  urg_.handle("MS0044072501100", 0.0);  // interval 1: every other scan, 2-char values
  const std::vector<SentScan> frames = urg_.due_frames(1.05);  // scans at 0.1 … 1.0
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_EQ(frames[1].scan_index - frames[0].scan_index, 2u);
  EXPECT_EQ(one_frame(frames[0].bytes).echo, "MS0044072501100");
  EXPECT_TRUE(urg_.streaming());
  EXPECT_EQ(urg_.handle("QT", 1.1), "QT\n00P\n\n");
  EXPECT_TRUE(urg_.due_frames(5.0).empty());
  EXPECT_EQ(urg_.handle("MD0044072501x00", 0.0), "MD0044072501x00\n06V\n\n");
}

TEST_F(UrgProtocolTest, TimeSyncAndReset) {
  EXPECT_EQ(urg_.handle("TM1", 0), "TM1\n04T\n\n");
  EXPECT_EQ(urg_.handle("TM0", 0), "TM0\n00P\n\n");
  EXPECT_EQ(urg_.handle("VV", 0), "VV\n0Bb\n\n");  // no other commands in adjust mode
  const scip::Frame tm = one_frame(urg_.handle("TM1", 2.5));
  ASSERT_EQ(tm.lines.size(), 1u);
  EXPECT_EQ(scip::decode(tm.lines[0].substr(0, 4)), 2500u);
  EXPECT_EQ(urg_.handle("TM2", 3), "TM2\n00P\n\n");
  EXPECT_EQ(urg_.handle("RS", 4), "RS\n00P\n\n");
  urg_.handle("BM", 4);
  scip::ScanRequest r;
  EXPECT_EQ(urg_.handle(scip::gd_command(r), 4.25), "");
  const std::vector<SentScan> sent = urg_.due_frames(5.0);
  ASSERT_EQ(sent.size(), 1u);
  const scip::ScanDecodeResult d = scip::decode_scan_frame(one_frame(sent[0].bytes), r, false, {});
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.scan.device_time_ms, 300u);  // the timer restarted at RS; the next scan after 250 ms
}

TEST_F(UrgProtocolTest, BootsInScip11WhenAskedUntilSwitched) {
  urg_.set_boot_in_scip1(true);
  urg_.power_on(0);
  EXPECT_FALSE(urg_.speaks_scip2());
  EXPECT_EQ(urg_.handle("QT", 0), "QT\nE\n\n");
  EXPECT_EQ(urg_.handle("SCIP2.0", 0), "SCIP2.0\n0\n\n");
  EXPECT_TRUE(urg_.speaks_scip2());
  EXPECT_EQ(urg_.handle("QT", 0), "QT\n00P\n\n");
  EXPECT_EQ(urg_.handle("SCIP2.0", 0), "SCIP2.0\n0Ee\n\n");
}

}  // namespace
}  // namespace osr::urg_emulator
