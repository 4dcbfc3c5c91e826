#pragma once
// The error every reader in `io` throws: one line naming the file, the key and what was
// expected. The `osr` program prints it and exits 1.

#include <stdexcept>
#include <string>

namespace osr::io {

class InputError : public std::runtime_error {
 public:
  // "FILE: KEY: WHAT" — key may be empty for errors about the file as a whole.
  InputError(const std::string& file, const std::string& key, const std::string& what);
};

}  // namespace osr::io
