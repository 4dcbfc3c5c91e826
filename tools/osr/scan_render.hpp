#pragma once
// A picture of a measured scan for people: top view (x right, y up) | side view (x right,
// z up), points coloured by label as in the PLY, objects' fitted axes drawn in white.

#include <string>

#include "osr/cloud/scan_measurement.hpp"

namespace osr::tools {

// Writes the PNG; throws io::InputError when it cannot.
void write_scan_png(const std::string& path, const PointGrid& grid,
                    const cloud::ScanMeasurement& m);

}  // namespace osr::tools
