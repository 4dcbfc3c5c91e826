#pragma once
// Images and clouds are about 1 MB a message, made and freed 60 or more times a second (the
// message, then roscpp's serialisation buffer). glibc maps blocks that large with mmap and gives
// them back to the kernel when freed, so every message faults its megabyte in again; kept in
// the heap instead, the pages are reused. Process-wide: the node, the recorder and the bench
// call it once at their start.

namespace osr::ros {

void keep_message_memory();

}  // namespace osr::ros
