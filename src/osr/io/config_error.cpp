#include "osr/io/config_error.hpp"

namespace osr::io {

namespace {
// One line whatever a file held: a value quoted from it may carry a newline or a control
// character, which would break the line (or the terminal).
std::string one_line(std::string s) {
  for (char& c : s)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == '\x7f') c = '?';
  return s;
}

std::string compose(const std::string& file, const std::string& key, const std::string& what) {
  return one_line(key.empty() ? file + ": " + what : file + ": key '" + key + "': " + what);
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& key, const std::string& what)
    : osr::Error(compose(file, key, what)) {}

}  // namespace osr::io
