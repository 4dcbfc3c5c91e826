#pragma once
// `scan_raw.txt`: a tilt scan as the head (or the simulator) recorded it, before assembly
// (lrf::RawTiltScan). Text, one LRF scan per line:
//
//   # osr scan_raw 1
//   # steps FIRST LAST
//   # fields: time_s pan_rad tilt_start_rad tilt_end_rad roll_rad ranges_mm...
//   T PAN TILT0 TILT1 ROLL R_FIRST ... R_LAST
//
// The five numbers are printed with %.9g, then LAST−FIRST+1 integer ranges in mm (< 20 = URG
// error code). Lines starting with '#' after the header are comments; blank lines are skipped.

#include <string>

#include "osr/lrf/raw_tilt_scan.hpp"

namespace osr::io {

// Reads a scan_raw file. Throws InputError naming the file and the line on a missing header,
// a wrong number of values, a non-number or a range outside 0..65535.
lrf::RawTiltScan read_scan_raw(const std::string& path);
// The same from text; `file` names it in errors.
lrf::RawTiltScan parse_scan_raw(const std::string& text, const std::string& file);

// Writes `scan` (every line must hold steps() ranges; else InputError naming the line).
void write_scan_raw(const std::string& path, const lrf::RawTiltScan& scan);
// The text write_scan_raw writes.
std::string format_scan_raw(const lrf::RawTiltScan& scan);

}  // namespace osr::io
