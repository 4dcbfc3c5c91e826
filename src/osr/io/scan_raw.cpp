#include "osr/io/scan_raw.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "osr/io/atomic_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/read_file.hpp"

namespace osr::io {

namespace {

constexpr const char* kScanRawMagic = "# osr scan_raw 1";
constexpr const char* kFields =
    "# fields: time_s pan_rad tilt_start_rad tilt_end_rad roll_rad ranges_mm...";

[[noreturn]] void fail_at(const std::string& file, int line_no, const std::string& what) {
  throw InputError(file, "", "line " + std::to_string(line_no) + ": " + what);
}

// Splits on spaces and tabs; a trailing CR (a file written on Windows) is dropped.
std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool parse_double(const std::string& s, double& value) {
  errno = 0;
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && !s.empty() && errno == 0 && std::isfinite(value);
}

bool parse_long(const std::string& s, long& value) {
  errno = 0;
  char* end = nullptr;
  value = std::strtol(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && !s.empty() && errno == 0;
}

// |angle| beyond a turn is no head angle: a corrupt line (1e300 rad would still give planes).
constexpr double kMaxAngleRad = 2 * 3.14159265358979323846;
// Beyond ~300 years from the epoch: no clock of the head's.
constexpr double kMaxTimeS = 1e10;

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

lrf::RawTiltScan parse_scan_raw(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  lrf::RawTiltScan scan;

  // Line 1: the format tag.
  if (!std::getline(in, line))
    throw InputError(file, "", "empty file (expected '" + std::string(kScanRawMagic) + "')");
  ++line_no;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kScanRawMagic) fail_at(file, line_no, "expected '" + std::string(kScanRawMagic) + "'");

  // Line 2: the step range.
  if (!std::getline(in, line)) fail_at(file, line_no + 1, "missing '# steps FIRST LAST'");
  ++line_no;
  {
    const std::vector<std::string> t = tokens(line);
    long first = 0, last = 0;
    if (t.size() != 4 || t[0] != "#" || t[1] != "steps" || !parse_long(t[2], first) ||
        !parse_long(t[3], last))
      fail_at(file, line_no, "expected '# steps FIRST LAST'");
    if (first < 0 || last < first || last > 100000)
      fail_at(file, line_no, "need 0 <= FIRST <= LAST (got " + t[2] + " " + t[3] + ")");
    scan.first_step = static_cast<int>(first);
    scan.last_step = static_cast<int>(last);
  }
  const std::size_t expected = 5 + static_cast<std::size_t>(scan.steps());

  while (std::getline(in, line)) {
    ++line_no;
    if (blank(line) || line[0] == '#') continue;
    const std::vector<std::string> t = tokens(line);
    if (t.size() != expected)
      fail_at(file, line_no,
              "expected " + std::to_string(expected) + " values (5 numbers + " +
                  std::to_string(scan.steps()) + " ranges), got " + std::to_string(t.size()));
    lrf::RawScanLine out;
    double* numbers[5] = {&out.time_s, &out.pan, &out.tilt_start, &out.tilt_end, &out.roll};
    static const char* names[5] = {"time_s", "pan_rad", "tilt_start_rad", "tilt_end_rad",
                                   "roll_rad"};
    for (int k = 0; k < 5; ++k)
      if (!parse_double(t[k], *numbers[k]))
        fail_at(file, line_no, std::string(names[k]) + " is not a finite number: '" + t[k] + "'");
    if (!(std::abs(out.time_s) <= kMaxTimeS))
      fail_at(file, line_no, "time_s " + t[0] + " is out of range (expected |t| ≤ 1e10 s)");
    for (int k = 1; k < 5; ++k)
      if (!(std::abs(*numbers[k]) <= kMaxAngleRad))
        fail_at(file, line_no,
                std::string(names[k]) + " " + t[k] + " is out of range (expected |angle| ≤ 2π)");
    out.ranges_mm.reserve(scan.steps());
    for (std::size_t k = 5; k < t.size(); ++k) {
      long r = 0;
      if (!parse_long(t[k], r) || r < 0 || r > 65535)
        fail_at(
            file, line_no,
            "range " + std::to_string(k - 5) + " is not an integer in 0..65535: '" + t[k] + "'");
      out.ranges_mm.push_back(static_cast<std::uint16_t>(r));
    }
    scan.lines.push_back(std::move(out));
  }
  if (scan.lines.empty()) throw InputError(file, "", "no scan lines after the header");
  return scan;
}

lrf::RawTiltScan read_scan_raw(const std::string& path) {
  return parse_scan_raw(read_regular_file(path, kMaxScanRawBytes, "scan_raw"), path);
}

std::string format_scan_raw(const lrf::RawTiltScan& scan) {
  std::string out;
  out += kScanRawMagic;
  out +=
      "\n# steps " + std::to_string(scan.first_step) + " " + std::to_string(scan.last_step) + "\n";
  out += kFields;
  out += '\n';
  char buf[32];
  for (std::size_t j = 0; j < scan.lines.size(); ++j) {
    const lrf::RawScanLine& line = scan.lines[j];
    if (static_cast<int>(line.ranges_mm.size()) != scan.steps())
      throw InputError("<scan_raw>", "",
                       "scan " + std::to_string(j) + " holds " +
                           std::to_string(line.ranges_mm.size()) + " ranges, expected " +
                           std::to_string(scan.steps()));
    const double numbers[5] = {line.time_s, line.pan, line.tilt_start, line.tilt_end, line.roll};
    for (int k = 0; k < 5; ++k) {
      std::snprintf(buf, sizeof buf, k == 0 ? "%.9g" : " %.9g", numbers[k]);
      out += buf;
    }
    for (std::uint16_t r : line.ranges_mm) {
      out += ' ';
      out += std::to_string(r);
    }
    out += '\n';
  }
  return out;
}

void write_scan_raw(const std::string& path, const lrf::RawTiltScan& scan) {
  std::string text;
  try {
    text = format_scan_raw(scan);
  } catch (const InputError& e) {
    throw InputError(path, "", std::string(e.what()).substr(std::string("<scan_raw>: ").size()));
  }
  write_file_atomically(path, text);
}

}  // namespace osr::io
