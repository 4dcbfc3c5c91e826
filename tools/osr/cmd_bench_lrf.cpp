// osr bench lrf: SCIP 2.0 decoding throughput of MD frames (framing + checksums + 3-character
// values), against the 10 scans/s a URG-04LX delivers.

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "osr/eval/bench_report.hpp"
#include "osr/lrf/scip_codec.hpp"
#include "osr/synthetic/synthetic_room.hpp"

namespace osr::tools {
namespace {

struct BenchLrfOptions {
  int frames = 2000;
  bool json = false;
};

void run(const BenchLrfOptions& o) {
  namespace scip = lrf::scip;
  const UrgParameters urg;
  synthetic::SyntheticRoom room;
  const scip::ScanRequest request;  // MD0044072501000: 682 values, the full field
  // A stream of distinct MD data frames of the synthetic room, as the device sends them.
  std::string stream;
  std::vector<std::uint16_t> steps;
  for (int k = 0; k < o.frames; ++k) {
    room.measure(urg, static_cast<std::uint64_t>(k), 0.1 * k, steps);
    const std::vector<std::uint16_t> values(steps.begin() + request.start_step,
                                            steps.begin() + request.end_step + 1);
    stream += scip::encode_scan_frame(scip::md_command(request), "99",
                                      static_cast<std::uint32_t>(100 * k), values,
                                      scip::Encoding::kThreeChar);
  }
  std::size_t decoded = 0;
  eval::BenchReport report("lrf");
  const double frame_ms = report.time_case("frame_md", [&] {
    scip::FrameParser parser;
    parser.feed(stream);
    std::size_t n = 0;
    while (auto e = parser.next()) n += e->is_frame;
    if (n != static_cast<std::size_t>(o.frames)) throw std::runtime_error("bench: lost frames");
  });
  const double decode_ms = report.time_case("frame_and_decode_md", [&] {
    scip::FrameParser parser;
    parser.feed(stream);
    decoded = 0;
    while (auto e = parser.next())
      if (e->is_frame && scip::decode_scan_frame(e->frame, request, true, urg).ok()) ++decoded;
    if (decoded != static_cast<std::size_t>(o.frames)) throw std::runtime_error("bench: bad frame");
  });
  report.add_ratio("frame_and_decode_md", "frame_md");
  const double mb_per_s = stream.size() / 1e6 / (decode_ms * 1e-3);
  const double scans_per_s = o.frames / (decode_ms * 1e-3);
  const double device_scans_per_s = 1.0 / urg.scan_period_s();
  report.add_figure("frames", o.frames);
  report.add_figure("bytes", static_cast<double>(stream.size()));
  report.add_figure("decode_mb_per_s", mb_per_s);
  report.add_figure("decode_scans_per_s", scans_per_s);
  report.add_figure("framing_only_mb_per_s", stream.size() / 1e6 / (frame_ms * 1e-3));
  report.add_figure("device_scans_per_s", device_scans_per_s);
  report.add_figure("ratio_vs_device", scans_per_s / device_scans_per_s);
  if (o.json) {
    std::printf("%s\n", report.to_json().dump(2).c_str());
    return;
  }
  std::printf("%s", report.to_text().c_str());
  std::printf("MD decoding: %.1f MB/s, %.0f scans/s = %.0f× the device's %.0f scans/s\n", mb_per_s,
              scans_per_s, scans_per_s / device_scans_per_s, device_scans_per_s);
}

}  // namespace

void add_bench_lrf_command(CLI::App& bench) {
  auto o = std::make_shared<BenchLrfOptions>();
  CLI::App* cmd =
      bench.add_subcommand("lrf", "SCIP 2.0 MD-frame decoding throughput (MB/s, scans/s)");
  cmd->add_option("--frames", o->frames, "MD frames (682 values each) in the decoded stream")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print the bench report as JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
