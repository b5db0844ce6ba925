#pragma once
// The raw .parts files: one uint8 body part (0..5, core/Types.h Part) per scan
// point, in the order of the scan's points.
#include <cstdint>
#include <string>
#include <vector>

namespace sf::io {

// Throws BadInput naming the file if it is missing, its size is not
// `expectedCount` bytes, or a value is not a part number (0..5).
std::vector<uint8_t> readParts(const std::string& path, size_t expectedCount);

// Atomic write; throws BadUsage for a value that is not a part number.
void writeParts(const std::string& path, const std::vector<uint8_t>& parts);

}  // namespace sf::io
