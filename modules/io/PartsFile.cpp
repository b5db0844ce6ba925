#include "io/PartsFile.h"
#include "core/Error.h"
#include "core/ScanCleaning.h"
#include "core/Types.h"
#include "io/AtomicFile.h"
#include "io/FileBuffer.h"

namespace sf::io {
namespace {
// Index of the first value that is neither a part number nor "not the body", or -1.
long firstInvalid(const uint8_t* values, size_t count) {
  for (size_t i = 0; i < count; ++i)
    if (values[i] >= kPartCount && values[i] != kNotBodyPart) return static_cast<long>(i);
  return -1;
}
}  // namespace

std::vector<uint8_t> readParts(const std::string& path, size_t expectedCount) {
  FileBuffer file = FileBuffer::load(path);
  if (file.size() != expectedCount)
    throwBadInput(path, "has " + std::to_string(file.size()) + " bytes but the scan has " +
                            std::to_string(expectedCount) + " points (one byte per point expected)");
  const auto* bytes = reinterpret_cast<const uint8_t*>(file.data());
  long bad = firstInvalid(bytes, file.size());
  if (bad >= 0)
    throwBadInput(path, "value " + std::to_string(bytes[bad]) + " at point " + std::to_string(bad) +
                            " is not a body part (0..5, 255 = not the body)");
  return std::vector<uint8_t>(bytes, bytes + file.size());
}

void writeParts(const std::string& path, const std::vector<uint8_t>& parts) {
  long bad = firstInvalid(parts.data(), parts.size());
  if (bad >= 0)
    throw Error(ErrorKind::BadUsage, "cannot write: value " + std::to_string(parts[bad]) + " at point " +
                                         std::to_string(bad) + " is not a body part (0..5, 255 = not the body)", path);
  AtomicFile file(path);
  file.write(parts.data(), parts.size());
  file.commit();
}

}  // namespace sf::io
