#include "osr/core/error.hpp"

#include <filesystem>

namespace osr::detail {

void throw_contract_violation(const char* condition, std::string_view message, const char* file,
                              int line) {
  const std::string where = std::filesystem::path(file).filename().string();
  throw ContractViolation(std::string(message) + " (" + condition + ", " + where + ":" +
                          std::to_string(line) + ")");
}

}  // namespace osr::detail
