#pragma once
// Pre-faults freshly allocated memory in one system call. On virtual machines
// a page fault costs tens of microseconds, so touching a 4 MB buffer page by
// page can cost more than parsing it; MADV_POPULATE_WRITE maps it in one go.
#include <cstddef>

namespace sf::io {

// Best effort: does nothing where the kernel lacks MADV_POPULATE_WRITE.
void prefaultForWrite(void* data, size_t bytes);

}  // namespace sf::io
