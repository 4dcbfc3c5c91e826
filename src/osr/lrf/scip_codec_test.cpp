#include "osr/lrf/scip_codec.hpp"

#include <gtest/gtest.h>

#include <random>

namespace osr::lrf::scip {
namespace {

// Feeds `bytes` and returns every event.
std::vector<FrameParser::Event> parse_all(FrameParser& parser, std::string_view bytes) {
  parser.feed(bytes);
  std::vector<FrameParser::Event> out;
  while (auto e = parser.next()) out.push_back(std::move(*e));
  return out;
}

Frame single_frame(std::string_view bytes) {
  FrameParser parser;
  const auto events = parse_all(parser, bytes);
  EXPECT_EQ(events.size(), 1u);
  EXPECT_TRUE(!events.empty() && events[0].is_frame);
  return events.empty() ? Frame{} : events[0].frame;
}

TEST(ScipCodecTest, ChecksumsOfTheSpecExamples) {
  // (Σ bytes & 0x3F) + 0x30, worked by hand: '0'+'0' = 0x60 → 0x20 + 0x30 = 'P'.
  EXPECT_EQ(checksum("00"), 'P');
  EXPECT_EQ(checksum("99"), 'b');
  EXPECT_EQ(checksum("02"), 'R');
  EXPECT_EQ(checksum("0E"), 'e');
  EXPECT_EQ(checksum("10"), 'Q');
  EXPECT_EQ(checksum("Hokuyo"), 'o');
  // Timestamps of real captures and their sums.
  EXPECT_EQ(checksum("ZR3h"), '7');
  EXPECT_EQ(checksum("0081"), '9');
  EXPECT_EQ(checksum("?ZYD"), 'f');
}

TEST(ScipCodecTest, KeyValueLinesOfThePpExample) {
  EXPECT_EQ(key_value_line("DMIN", "20"), "DMIN:20;4");
  EXPECT_EQ(key_value_line("DMAX", "5600"), "DMAX:5600;_");
  EXPECT_EQ(key_value_line("AMIN", "44"), "AMIN:44;7");
  EXPECT_EQ(key_value_line("AMAX", "725"), "AMAX:725;o");
  EXPECT_EQ(key_value_line("AFRT", "384"), "AFRT:384;6");
  EXPECT_EQ(key_value_line("SCAN", "600"), "SCAN:600;e");
  EXPECT_EQ(key_value_line("ARES", "1024"), "ARES:1024;\\");  // the spec page prints '/'
}

TEST(ScipCodecTest, EncodingsOfTheSpecExamples) {
  // 'C' = 0x43 → 19, 'B' → 18: 19·64 + 18 = 1234.
  EXPECT_EQ(encode(1234, 2), "CB");
  EXPECT_EQ(encode(5432, 3), "1Dh");
  EXPECT_EQ(encode(16000000, 4), "m2@0");
  EXPECT_EQ(decode("CB"), 1234u);
  EXPECT_EQ(decode("1Dh"), 5432u);
  EXPECT_EQ(decode("m2@0"), 16000000u);
  EXPECT_EQ(decode("ZR3h"), 11149560u);
  EXPECT_EQ(decode("0081"), 513u);
  EXPECT_EQ(decode("?ZYD"), 4106836u);
  EXPECT_EQ(encode(4095, 2), "oo");  // the 2-character ceiling
  EXPECT_EQ(encode(0, 3), "000");
  EXPECT_FALSE(decode("/0"));  // 0x2F is below the alphabet
  EXPECT_FALSE(decode("p0"));  // 0x70 is above it
  EXPECT_FALSE(decode(""));
  EXPECT_FALSE(decode("00000"));
}

TEST(ScipCodecTest, CommandsHaveTheirFixedWidthFields) {
  ScanRequest r;
  EXPECT_EQ(md_command(r), "MD0044072501000");
  EXPECT_EQ(gd_command(r), "GD0044072501");
  r.encoding = Encoding::kTwoChar;
  r.cluster = 3;
  r.interval = 2;
  r.scans = 15;
  r.tag = "ab";
  EXPECT_EQ(md_command(r), "MS0044072503215;ab");
  EXPECT_EQ(gd_command(r), "GS0044072503;ab");
  EXPECT_EQ(r.values(), 228);  // ceil(682 / 3)
  EXPECT_EQ(r.validate(), "");
  r.tag = std::string(17, 'a');
  EXPECT_NE(r.validate(), "");

  const ParsedScanCommand p = parse_scan_command(parse_command("MS0044072503215;ab"));
  EXPECT_EQ(p.error_status, "");
  EXPECT_EQ(p.request.start_step, 44);
  EXPECT_EQ(p.request.end_step, 725);
  EXPECT_EQ(p.request.cluster, 3);
  EXPECT_EQ(p.request.interval, 2);
  EXPECT_EQ(p.request.scans, 15);
  EXPECT_EQ(p.request.tag, "ab");
  EXPECT_EQ(p.request.encoding, Encoding::kTwoChar);
  EXPECT_EQ(parse_scan_command(parse_command("MD00x4072501000")).error_status, "01");
  EXPECT_EQ(parse_scan_command(parse_command("MD004407x501000")).error_status, "02");
  EXPECT_EQ(parse_scan_command(parse_command("MD00440725x1000")).error_status, "03");
  EXPECT_EQ(parse_scan_command(parse_command("MD0725004401000")).error_status, "05");
  EXPECT_EQ(parse_scan_command(parse_command("MD004407250100x")).error_status, "07");
  EXPECT_EQ(parse_scan_command(parse_command("MD00440725010")).error_status, "0C");
  EXPECT_EQ(parse_scan_command(parse_command("GD0044072501;a-b")).error_status, "0H");
  EXPECT_EQ(parse_command("SCIP2.0").symbol, "SCIP2.0");
}

TEST(ScipCodecTest, AFullMdFrameWorkedByHand) {
  // MD of steps 44–46, one scan: 1234 → "0CB", 5432 → "1Dh", 20 → "00D"; the data sum is
  // Σ = 566, 566 & 63 = 54, + 48 = 'f'. Timestamp 513 = "0081" + '9'. Echo count now 00.
  const std::string bytes = "MD0044004601000\n99b\n00819\n0CB1Dh00Df\n\n";
  EXPECT_EQ(encode_scan_frame("MD0044004601000", "99", 513, {1234, 5432, 20}, Encoding::kThreeChar),
            bytes);
  ScanRequest r;
  r.end_step = 46;
  r.scans = 1;
  int remaining = -1;
  const ScanDecodeResult d = decode_scan_frame(single_frame(bytes), r, true, {}, &remaining);
  ASSERT_TRUE(d.ok()) << d.detail;
  EXPECT_EQ(remaining, 0);
  EXPECT_EQ(d.scan.device_time_ms, 513u);
  EXPECT_EQ(d.scan.ranges_mm, (std::vector<std::uint16_t>{1234, 5432, 20}));
  EXPECT_DOUBLE_EQ(d.scan.range_m(0), 1.234);
  EXPECT_FALSE(d.scan.is_error(2));
  // The first reply of an MD is echo + 00P + empty line.
  EXPECT_EQ(encode_reply("MD0044004601001", "00"), "MD0044004601001\n00P\n\n");
  EXPECT_EQ(encode_reply("BM", "02"), "BM\n02R\n\n");
}

TEST(ScipCodecTest, AFullGdReplyIs2134BytesIn32Lines) {
  // 682 × 3 = 2046 characters = 31 lines of 64 + one of 62 (ALGORITHMS.md §5.1).
  std::vector<std::uint16_t> values(682, 1000);
  const std::string reply =
      encode_scan_frame("GD0044072501", "00", 0, values, Encoding::kThreeChar);
  EXPECT_EQ(reply.size(), 2134u);
  const std::vector<std::string> block = encode_data_block(values, Encoding::kThreeChar);
  ASSERT_EQ(block.size(), 32u);
  EXPECT_EQ(block[0].size(), 65u);
  EXPECT_EQ(block[31].size(), 63u);
  // A value split across two lines: line 0 ends inside value 21 (64 = 21·3 + 1).
  const ScanDecodeResult d = decode_scan_frame(single_frame(reply), ScanRequest{}, false, {});
  ASSERT_TRUE(d.ok()) << d.detail;
  EXPECT_EQ(d.scan.ranges_mm, values);
}

TEST(ScipCodecTest, DecodeOfEncodeIsIdentityOverRandomScans) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    ScanRequest r;
    r.start_step = std::uniform_int_distribution<int>(0, 700)(rng);
    r.end_step = std::uniform_int_distribution<int>(r.start_step, 768)(rng);
    r.cluster = std::uniform_int_distribution<int>(0, 5)(rng);
    r.encoding = trial % 2 ? Encoding::kTwoChar : Encoding::kThreeChar;
    r.scans = std::uniform_int_distribution<int>(0, 99)(rng);
    const int max = r.encoding == Encoding::kTwoChar ? 4095 : 65535;
    std::uniform_int_distribution<int> range(0, max);
    std::vector<std::uint16_t> values(static_cast<std::size_t>(r.values()));
    for (auto& v : values) v = static_cast<std::uint16_t>(range(rng));
    const std::uint32_t ts = std::uniform_int_distribution<std::uint32_t>(0, 0xFFFFFF)(rng);
    const bool continuous = trial % 3 != 0;
    std::string echo = continuous ? md_command(r) : gd_command(r);
    if (continuous) echo.replace(13, 2, "07");
    const std::string bytes =
        encode_scan_frame(echo, continuous ? "99" : "00", ts, values, r.encoding);
    int remaining = -1;
    const ScanDecodeResult d =
        decode_scan_frame(single_frame(bytes), r, continuous, {}, &remaining);
    ASSERT_TRUE(d.ok()) << d.detail << " trial " << trial;
    EXPECT_EQ(d.scan.ranges_mm, values);
    EXPECT_EQ(d.scan.device_time_ms, ts);
    if (continuous) {
      EXPECT_EQ(remaining, 7);
    }
  }
}

TEST(ScipCodecTest, EveryCorruptionOfAScanFrameIsRejected) {
  std::vector<std::uint16_t> values(682);
  for (std::size_t k = 0; k < values.size(); ++k)
    values[k] = static_cast<std::uint16_t>(20 + 7 * k);
  const std::string good =
      encode_scan_frame("GD0044072501", "00", 1234, values, Encoding::kThreeChar);
  int rejected = 0, total = 0;
  // Dropping any single byte must never yield a scan (only whole and correct, or nothing).
  for (std::size_t pos = 0; pos + 2 < good.size(); pos += 7) {
    std::string bad = good;
    bad.erase(pos, 1);
    FrameParser parser;
    parser.feed(bad);
    parser.reset();
    ++total;
    bool got_scan = false;
    while (auto e = parser.next())
      if (e->is_frame && decode_scan_frame(e->frame, ScanRequest{}, false, {}).ok())
        got_scan = true;
    rejected += !got_scan;
  }
  EXPECT_EQ(rejected, total);
  // A changed data character makes its line's sum wrong.
  std::string flipped = good;
  flipped[200] = flipped[200] == '0' ? '1' : '0';
  EXPECT_EQ(decode_scan_frame(single_frame(flipped), ScanRequest{}, false, {}).error,
            DecodeError::kBadChecksum);
  // A wrong status, a wrong echo.
  EXPECT_EQ(
      decode_scan_frame(single_frame("GD0044072501\n10Q\n\n"), ScanRequest{}, false, {}).error,
      DecodeError::kBadStatus);
  EXPECT_EQ(
      decode_scan_frame(single_frame("GD0044072501\n10R\n\n"), ScanRequest{}, false, {}).error,
      DecodeError::kBadStatusChecksum);
  std::string echo = good;
  echo[11] = '2';
  EXPECT_EQ(decode_scan_frame(single_frame(echo), ScanRequest{}, false, {}).error,
            DecodeError::kBadEcho);
  ScanRequest other;
  other.end_step = 724;  // one value fewer expected
  EXPECT_EQ(decode_scan_frame(single_frame(good), other, false, {}).error, DecodeError::kBadEcho);
  EXPECT_EQ(decode_scan_frame(single_frame(good), ScanRequest{}, true, {}).error,
            DecodeError::kBadStatus);
}

TEST(ScipCodecTest, PpReplyGivesTheParameters) {
  const std::string reply = encode_reply(
      "PP", "00",
      {key_value_line("MODL", "URG-04LX(Hokuyo Automatic Co.,Ltd.)"), key_value_line("DMIN", "20"),
       key_value_line("DMAX", "5600"), key_value_line("ARES", "1024"), key_value_line("AMIN", "44"),
       key_value_line("AMAX", "725"), key_value_line("AFRT", "384"),
       key_value_line("SCAN", "600")});
  const KeyValueResult kv = decode_key_values(single_frame(reply));
  ASSERT_TRUE(kv.ok()) << kv.detail;
  UrgParameters p;
  p.first_step = 0;
  ASSERT_EQ(parameters_from_pp(kv.values, p), DecodeError::kNone);
  EXPECT_EQ(p.first_step, 44);
  EXPECT_EQ(p.max_range_mm, 5600);
  EXPECT_EQ(p.model, "URG-04LX(Hokuyo Automatic Co.,Ltd.)");
  // The spec's typeset "ARES:1024;/" has a wrong sum.
  EXPECT_EQ(decode_key_values(single_frame("PP\n00P\nARES:1024;/\n\n")).error,
            DecodeError::kBadChecksum);
  // A sum that covers the ';' too is tolerated, as the URG library does.
  EXPECT_TRUE(decode_key_values(
                  single_frame(std::string("PP\n00P\nDMIN:20;") + checksum("DMIN:20;") + "\n\n"))
                  .ok());
  auto missing = kv.values;
  missing.erase("AFRT");
  std::string why;
  EXPECT_EQ(parameters_from_pp(missing, p, &why), DecodeError::kMissingKey);
  EXPECT_EQ(why, "PP lacks a numeric AFRT");
  missing = kv.values;
  missing["SCAN"] = "6x0";
  EXPECT_EQ(parameters_from_pp(missing, p), DecodeError::kMissingKey);
}

TEST(ScipCodecTest, ParserReportsGarbageAndResynchronises) {
  FrameParser parser;
  const std::string good = "QT\n00P\n\n";
  // Garbage byte inside a frame, then a good frame: one error, then the frame.
  auto events = parse_all(parser, "VV\n00\x01P\nXX\n\n" + good);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_FALSE(events[0].is_frame);
  EXPECT_EQ(events[0].error, StreamError::kBadByte);
  ASSERT_TRUE(events[1].is_frame);
  EXPECT_EQ(events[1].frame.echo, "QT");
  EXPECT_TRUE(events[1].frame.status_ok());
  // An over-long line.
  events = parse_all(parser, std::string(500, 'A') + "\n\n" + good);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].error, StreamError::kLineTooLong);
  EXPECT_TRUE(events[1].is_frame);
  // A frame that never ends.
  std::string endless;
  for (int i = 0; i < 100; ++i) endless += "AB\n";
  events = parse_all(parser, endless + "\n" + good);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].error, StreamError::kTooManyLines);
  EXPECT_TRUE(events[1].is_frame);
  // A line without its LF when the stream is cut.
  events = parse_all(parser, "QT\n00");
  EXPECT_TRUE(events.empty());
  EXPECT_TRUE(parser.in_frame());
  parser.reset();
  events = parse_all(parser, good);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].error, StreamError::kTruncated);
  EXPECT_TRUE(events[1].is_frame);
  // Frames split at every byte boundary come out whole.
  FrameParser bytewise;
  std::vector<FrameParser::Event> got;
  for (char c : good + good) {
    auto more = parse_all(bytewise, std::string_view(&c, 1));
    got.insert(got.end(), more.begin(), more.end());
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[1].frame.status_line, "00P");
  // Stray empty lines between frames are ignored (the URG library sends a bare LF).
  EXPECT_EQ(parse_all(parser, "\n\n\n" + good).size(), 1u);
}

}  // namespace
}  // namespace osr::lrf::scip
