#pragma once
// Process-wide, once at start-up: freed heap memory is kept for reuse instead
// of being returned to the system, large blocks come from the heap too (not
// from fresh mmap pages), every thread allocates from that one heap, and its
// first 256 MB are marked for transparent huge pages. Each fresh page costs a
// page fault, and on these virtual machines a fault is dear (~9 us):
// `shapefactor process` of the dense scan faulted 24,000 times (0.2 s of
// system time) with glibc's defaults and about 2,100 times with this
// (docs/performance.md). The price: the process keeps its peak heap size.
namespace sf {

void keepFreedHeapForReuse();

}  // namespace sf
