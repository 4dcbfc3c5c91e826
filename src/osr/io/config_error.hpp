#pragma once
// The error every reader in `io` throws: one line naming the file, the key and what was
// expected. An osr::Error (docs/errors.md): the `osr` program prints it and exits 1.

#include <string>

#include "osr/core/error.hpp"

namespace osr::io {

class InputError : public osr::Error {
 public:
  // "FILE: KEY: WHAT" — key may be empty for errors about the file as a whole.
  InputError(const std::string& file, const std::string& key, const std::string& what);
};

}  // namespace osr::io
