#include "osr/ros/message_memory.hpp"

#include <malloc.h>

namespace osr::ros {

void keep_message_memory() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);   // blocks up to 64 MiB come from the heap
  mallopt(M_TRIM_THRESHOLD, 256 << 20);  // and the heap keeps up to 256 MiB free
}

}  // namespace osr::ros
