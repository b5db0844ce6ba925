// libFuzzer harness: shapefactor::parseModel() on arbitrary bytes. One input
// holds both files of a model: the JSON sidecar, the separator line, then the
// PLY (no separator: all sidecar, empty PLY). sf::Error is the expected answer
// to bad input; anything else (other exceptions, sanitizer reports, leaks,
// huge allocations) is a bug. A model that parses is also morphed once, so
// data the parser accepts must be usable.
#include "core/Error.h"
#include "shapefactor/ModelFile.h"
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {
constexpr std::string_view kSeparator = "\n--- model.ply ---\n";  // also in make-fuzz-seeds.py
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const size_t cut = input.find(kSeparator);
  const std::string_view sidecar = input.substr(0, cut);
  const std::string_view ply =
      cut == std::string_view::npos ? std::string_view() : input.substr(cut + kSeparator.size());
  try {
    const sf::shapefactor::Model model = sf::shapefactor::parseModel(ply, "fuzz.ply", sidecar, "fuzz.json");
    model.morph({});
  } catch (const sf::Error&) {
  }
  return 0;
}
