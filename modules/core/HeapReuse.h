#pragma once
// Process-wide, once at start-up: freed heap memory is kept for reuse instead
// of being returned to the system, and large blocks come from the heap too
// (not from fresh mmap pages). Each fresh page costs a page fault, and on
// these virtual machines a fault is dear: `shapefactor process` of the dense
// scan faulted 24,000 times (0.2 s of system time) with glibc's defaults and
// 10,000 times with this. The price: the process keeps its peak heap size.
namespace sf {

void keepFreedHeapForReuse();

}  // namespace sf
