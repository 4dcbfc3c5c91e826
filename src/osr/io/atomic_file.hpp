#pragma once
// Writes a whole file through a temporary beside it and a rename, so a failed or interrupted
// write never leaves a half-written file where the user's old one was.

#include <string>
#include <string_view>

namespace osr::io {

// Throws InputError(path, "", why) when the file cannot be written or replaced; the temporary
// (`path` + ".tmp") is removed then.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace osr::io
