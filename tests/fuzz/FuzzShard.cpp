// libFuzzer harness: FitShard::parse() on arbitrary bytes. A shard ends with a
// checksum of everything before it, so random mutations would stop there: the
// harness parses each input as it is and once more with the checksum made
// right, which takes the mutations into the counts, layout and sums. sf::Error
// is the expected answer to bad input; anything else (other exceptions,
// sanitizer reports, leaks, huge allocations) is a bug. A shard that parses is
// encoded again (the same bytes must come back), merged with itself (refused:
// the same bodies twice) and solved, so data the parser accepts is usable.
#include "core/Error.h"
#include "shapefactor/FitShard.h"
#include <cstddef>
#include <cstdint>
#include <string>

namespace {

void parseAndUse(const std::string& bytes) {
  using namespace sf::shapefactor;
  try {
    FitShard shard = FitShard::parse(bytes, "fuzz.acc");
    if (shard.encode() != bytes) __builtin_trap();  // parse and encode disagree
    try {
      shard.merge(FitShard::parse(bytes, "again.acc"), "again.acc");
      if (shard.sums().count() > 0) __builtin_trap();  // the same bodies twice were accepted
    } catch (const sf::Error&) {
    }
    FitOptions options = shard.options();
    options.measureReference = options.calibrateSizes = false;  // tiny layouts are no bodies to measure
    FitShard(shard.sums(), options).solve();
  } catch (const sf::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  parseAndUse(bytes);
  if (size >= 16) {
    const uint64_t sum = sf::shapefactor::shardChecksum(std::string_view(bytes).substr(0, size - 8));
    for (int i = 0; i < 8; ++i) bytes[size - 8 + size_t(i)] = char((sum >> (8 * i)) & 0xff);
    parseAndUse(bytes);
  }
  return 0;
}
