#include "osr/io/output_path.hpp"

#include <filesystem>
#include <system_error>

#include "osr/io/config_error.hpp"

namespace osr::io {

void check_output_file(const std::string& path, bool force, const std::string& flag) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("<empty path>", flag, "expected a file name");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) throw InputError(path, flag, "is a folder, expected a file name");
  if (fs::exists(st)) {
    if (!fs::is_regular_file(st))
      throw InputError(path, flag, "exists and is not a regular file; osr will not replace it");
    if (!force) throw InputError(path, flag, "already exists; pass --force to replace it");
  }
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::is_directory(folder, ec))
    throw InputError(path, flag, "folder " + folder.string() + " does not exist");
}

}  // namespace osr::io
