#pragma once
// The emulators' fault lists, "NAME=NUMBER,NAME=NUMBER" (or "none"): split once, for the URG's
// and the stepper board's fault options alike.

#include <functional>
#include <string>
#include <string_view>

namespace osr::urg_emulator::detail {

// Calls `set(name, value)` for each item; `set` returns false for a name it does not know.
// Empty `*error` on success, else which item was wrong (`unknown` lists the known names).
void parse_fault_list(std::string_view text, const std::string& what, const std::string& known,
                      const std::function<bool(std::string_view name, double value)>& set,
                      std::string* error);

}  // namespace osr::urg_emulator::detail
