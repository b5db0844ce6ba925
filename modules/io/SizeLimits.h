#pragma once
// Refuses header-declared point counts above ReadOptions::maxPoints before any
// allocation, so a corrupt or hostile header cannot exhaust memory.
#include <cstddef>
#include <string>

namespace sf::io {

// `bytesPerPoint` is what one point costs in memory once read.
void checkPointCount(const std::string& path, size_t declared, size_t maxPoints,
                     size_t bytesPerPoint);

}  // namespace sf::io
