#include "io/PageFaults.h"
#include <cstdint>
#include <sys/mman.h>
#include <unistd.h>

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23  // Linux 5.14; older kernels answer EINVAL, which is fine
#endif

namespace sf::io {

void prefaultForWrite(void* data, size_t bytes) {
  static const auto page = static_cast<uintptr_t>(::sysconf(_SC_PAGESIZE));
  constexpr size_t kWorthIt = 256 * 1024;  // below this the faults are cheap enough
  if (bytes < kWorthIt || page == 0) return;
  auto begin = reinterpret_cast<uintptr_t>(data);
  uintptr_t first = (begin + page - 1) & ~(page - 1);  // madvise needs page-aligned ranges
  uintptr_t last = (begin + bytes) & ~(page - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
}

}  // namespace sf::io
