#pragma once
// Shared by the configuration readers' tests: the error a parser gives for its default text
// with one edit applied.

#include <gtest/gtest.h>

#include <string>

#include "osr/io/config_error.hpp"

namespace osr::io::testing {

// `text` with the first occurrence of `from` replaced by `to`. (Plain text, not std::regex:
// GCC 12's regex trips -Wmaybe-uninitialized under the sanitizers.)
inline std::string replace_first(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "not found: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The InputError message `parse(edited text)` throws, "no error" when it throws none.
template <typename Parse>
std::string error_after_edit(const std::string& text, const std::string& from,
                             const std::string& to, Parse parse) {
  try {
    parse(replace_first(text, from, to));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace osr::io::testing
