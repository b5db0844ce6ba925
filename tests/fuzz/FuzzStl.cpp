// libFuzzer harness: parseStl() on arbitrary bytes. sf::Error is the expected
// answer to bad input; anything else (other exceptions, sanitizer reports,
// leaks, huge allocations) is a bug.
#include "FuzzReader.h"
#include "io/StlReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return sf::fuzz::parseBytes(data, size, "fuzz.stl", sf::io::parseStl);
}
