// libFuzzer harness: decodeBodyMeta() on arbitrary bytes (the metadata line of
// a body file, read by `measure`, `fit` and `grade` from files users bring).
// sf::Error is the expected answer to bad input; anything else is a bug. What
// decodes must encode and decode again to the same record.
#include "bodyfile/BodyFileMeta.h"
#include "core/Error.h"
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string line = std::string(sf::kBodyMetaMarker) + " " +
                           std::string(reinterpret_cast<const char*>(data), size);
  std::optional<sf::BodyFileMeta> meta;
  try {
    meta = sf::decodeBodyMeta(line, "fuzz.ply");
  } catch (const sf::Error&) {
    return 0;
  }
  if (!meta) std::abort();  // the marker is there: a record or an error
  const std::optional<sf::BodyFileMeta> back = sf::decodeBodyMeta(sf::encodeBodyMeta(*meta), "again.ply");
  if (!back || back->rays != meta->rays || back->ringsPerPart != meta->ringsPerPart ||
      back->levels != meta->levels || back->fromScan != meta->fromScan ||
      back->landmarks.size() != meta->landmarks.size() || back->density != meta->density)
    std::abort();
  return 0;
}
