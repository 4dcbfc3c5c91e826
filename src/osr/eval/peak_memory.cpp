#include "osr/eval/peak_memory.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace osr::eval {

double peak_memory_mib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream ss(line.substr(6));
      double kib = 0;
      ss >> kib;
      return kib / 1024.0;
    }
  }
  return 0.0;
}

}  // namespace osr::eval
