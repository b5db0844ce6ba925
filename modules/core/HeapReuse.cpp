#include "core/HeapReuse.h"

#include <malloc.h>

namespace sf {

void keepFreedHeapForReuse() {
  mallopt(M_MMAP_MAX, 0);              // large blocks from the heap too, not fresh mmap pages
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // keep up to 1 GB of free heap for reuse
}

}  // namespace sf
