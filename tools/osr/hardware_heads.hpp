#pragma once
// The real head from a config's `hardware:` section (docs/hardware.md), for every subcommand
// that takes --head hw (osr run, osr ros, osr record).

#include <memory>

#include "head_options.hpp"
#include "osr/head/hardware_head.hpp"

namespace osr::tools {

// Opens the cameras, the stepper board and the URG named in `head.config`'s hardware: section.
// Throws CLI::ValidationError without --config, io::InputError for a bad section, and the
// devices' errors when they cannot be opened.
std::unique_ptr<head::HardwareHead> open_hardware_head(const HeadOptions& head);

}  // namespace osr::tools
