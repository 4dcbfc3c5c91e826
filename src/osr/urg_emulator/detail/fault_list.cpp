#include "osr/urg_emulator/detail/fault_list.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace osr::urg_emulator::detail {
namespace {

bool parse_number(std::string_view s, double& v) {
  const std::string text(s);
  char* end = nullptr;
  errno = 0;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && errno == 0 && std::isfinite(v);
}

}  // namespace

void parse_fault_list(std::string_view text, const std::string& what, const std::string& known,
                      const std::function<bool(std::string_view name, double value)>& set,
                      std::string* error) {
  error->clear();
  if (text.empty() || text == "none") return;
  while (!text.empty()) {
    const std::size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    const std::size_t eq = item.find('=');
    double v = 0;
    if (eq == std::string_view::npos || !parse_number(item.substr(eq + 1), v)) {
      *error = what + " '" + std::string(item) + "' is not NAME=NUMBER";
      return;
    }
    const std::string_view name = item.substr(0, eq);
    if (!set(name, v)) {
      *error = "unknown " + what + " '" + std::string(name) + "' (" + known + ")";
      return;
    }
  }
}

}  // namespace osr::urg_emulator::detail
