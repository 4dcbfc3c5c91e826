#include "osr/io/config_error.hpp"

namespace osr::io {

namespace {
std::string compose(const std::string& file, const std::string& key, const std::string& what) {
  return key.empty() ? file + ": " + what : file + ": key '" + key + "': " + what;
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& key, const std::string& what)
    : osr::Error(compose(file, key, what)) {}

}  // namespace osr::io
