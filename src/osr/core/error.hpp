#pragma once
// The one error policy of osr (docs/errors.md). Everything osr throws derives
// from osr::Error, and only the tools (and a user's own program) catch it:
// - InvalidOptions: an options struct whose validate() failed, at a public entry point. Every
//   public function that takes options calls require_valid() first, so a bad option is one
//   clear message, never a division by zero deeper down.
// - ContractViolation: a violated precondition (a programmer error: sizes that disagree, an
//   index out of range), raised by OSR_CHECK, which is always on, also in release builds.
// - io::InputError (a bad file) and lrf::DeviceError (a device that failed) derive from it too.
// Expected outcomes that are not errors (no plane found, a frame with a bad checksum, a
// target lost) are values: std::optional, a result struct or an enum with a reason.

#include <stdexcept>
#include <string>
#include <string_view>

namespace osr {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InvalidOptions : public Error {
 public:
  using Error::Error;
};

class ContractViolation : public Error {
 public:
  using Error::Error;
};

namespace detail {
[[noreturn]] void throw_contract_violation(const char* condition, std::string_view message,
                                           const char* file, int line);
}  // namespace detail

// Throws InvalidOptions("WHERE: WHAT") when options.validate() names a problem.
template <typename Options>
void require_valid(const Options& options, std::string_view where) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw InvalidOptions(std::string(where) + ": " + problem);
}

}  // namespace osr

// Always-on precondition check: throws osr::ContractViolation naming the condition, the
// message and the source line.
#define OSR_CHECK(condition, message)                                                     \
  do {                                                                                    \
    if (!(condition)) {                                                                   \
      ::osr::detail::throw_contract_violation(#condition, (message), __FILE__, __LINE__); \
    }                                                                                     \
  } while (false)
