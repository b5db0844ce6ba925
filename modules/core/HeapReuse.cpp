#include "core/HeapReuse.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#include <cstdint>
#include <cstdlib>

namespace sf {

void keepFreedHeapForReuse() {
  mallopt(M_MMAP_MAX, 0);              // large blocks from the heap too, not fresh mmap pages
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // keep up to 1 GB of free heap for reuse
  // Every thread allocates from that heap (the Studio runs the pipeline on a
  // worker thread, whose own arena would fault in 4 KB pages again).
  mallopt(M_ARENA_MAX, 1);
  // Grow the heap once by a large untouched block and ask for transparent
  // huge pages on it: a first touch then faults 2 MB at a time instead of
  // 4 KB. Freed, the block stays as the heap's free top (the trim threshold
  // above); pages not touched cost no memory.
  constexpr size_t kReserve = size_t(256) << 20, kHuge = size_t(2) << 20;
  if (void* block = std::malloc(kReserve)) {
    const uintptr_t begin = (uintptr_t(block) + kHuge - 1) & ~(kHuge - 1);
    const uintptr_t end = (uintptr_t(block) + kReserve) & ~(kHuge - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    std::free(block);
  }
}

}  // namespace sf
