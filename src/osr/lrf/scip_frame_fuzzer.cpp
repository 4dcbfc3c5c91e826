// libFuzzer target for the SCIP 2.0 stream parser and reply decoders: arbitrary device bytes,
// fed in arbitrary pieces, must never crash, read out of bounds or hand out a scan whose size
// differs from the request's.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "osr/lrf/scip_codec.hpp"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace scip = osr::lrf::scip;
  if (size == 0) return 0;
  // The first byte picks the piece size, so frames are split at every kind of boundary.
  const std::size_t piece = 1 + data[0] % 97;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  scip::FrameParser parser;
  const osr::UrgParameters urg;
  scip::ScanRequest full;   // MD/GD 44–725, 3-character values
  scip::ScanRequest small;  // a short two-character request
  small.start_step = 100;
  small.end_step = 110;
  small.cluster = 2;
  small.encoding = scip::Encoding::kTwoChar;
  auto drain = [&] {
    while (std::optional<scip::FrameParser::Event> e = parser.next()) {
      if (!e->is_frame) continue;
      const scip::Frame& f = e->frame;
      check(f.echo.size() <= scip::FrameParser::kMaxLineLength);
      check(f.lines.size() + 2 <= scip::FrameParser::kMaxFrameLines);
      for (const scip::ScanRequest* r : {&full, &small})
        for (bool continuous : {false, true}) {
          int remaining = -1;
          const scip::ScanDecodeResult d =
              scip::decode_scan_frame(f, *r, continuous, urg, &remaining);
          if (d.ok()) {
            check(static_cast<int>(d.scan.size()) == r->values());
            check(d.scan.device_time_ms <= 0xFFFFFF);
            if (continuous) check(remaining >= 0 && remaining <= 99);
          }
        }
      const scip::KeyValueResult kv = scip::decode_key_values(f);
      if (kv.ok()) {
        osr::UrgParameters p;
        if (scip::parameters_from_pp(kv.values, p) == scip::DecodeError::kNone)
          check(p.validate().empty());
      }
      (void)scip::parse_scan_command(scip::parse_command(f.echo));
    }
  };
  for (std::size_t i = 0; i < bytes.size(); i += piece) {
    parser.feed(bytes.substr(i, piece));
    drain();
  }
  parser.reset();
  drain();
  return 0;
}
