#pragma once
// Outputs are checked before a command writes anything: a command writes all its files or
// none, and replaces an existing file only when the user passed --force.

#include <string>

namespace osr::io {

// Throws InputError(path, flag, why) unless `path` can be written: a name (not a folder), in
// a folder that exists, and not an existing file unless `force`. Writes nothing.
void check_output_file(const std::string& path, bool force, const std::string& flag);

}  // namespace osr::io
