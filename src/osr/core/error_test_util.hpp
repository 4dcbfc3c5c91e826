#pragma once
// Test helpers for the error policy (docs/errors.md).

#include <string>

#include "osr/core/error.hpp"

namespace osr {

// The message of the InvalidOptions `call` throws, "" when it throws none.
template <typename Call>
std::string invalid_options_message(Call call) {
  try {
    call();
  } catch (const InvalidOptions& e) {
    return e.what();
  }
  return "";
}

}  // namespace osr
