// libFuzzer harness: parsePcd() on arbitrary bytes. sf::Error is the expected
// answer to bad input; anything else (other exceptions, sanitizer reports,
// leaks, huge allocations) is a bug.
#include "FuzzReader.h"
#include "io/PcdReader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return sf::fuzz::parseBytes(data, size, "fuzz.pcd", sf::io::parsePcd);
}
