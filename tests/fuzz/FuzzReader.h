#pragma once
// Shared by the reader harnesses: parse an in-memory buffer the way readScan()
// does (parser, then validation), accepting only sf::Error as a failure.
#include "core/Error.h"
#include "io/CloudValidation.h"
#include "io/FileBuffer.h"
#include "io/ReadOptions.h"
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sf::fuzz {

using Parser = PointCloud (*)(const io::FileBuffer&, const io::ReadOptions&);

inline int parseBytes(const uint8_t* data, size_t size, const char* name, Parser parse) {
  const io::FileBuffer file =
      io::FileBuffer::fromMemory(std::string_view(reinterpret_cast<const char*>(data), size), name);
  io::ReadOptions opts;
  opts.minPoints = 1;           // reach the face and property code with tiny inputs
  opts.maxPoints = 1'000'000;   // the declared-count check, at a size the fuzzer can afford
  try {
    const PointCloud cloud = parse(file, opts);
    io::validateCloud(cloud, name, opts);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace sf::fuzz
