#pragma once
// The header of a PLY file: encoding, elements and their properties.
#include "io/FileBuffer.h"
#include "io/PlyType.h"
#include <string>
#include <vector>

namespace sf::io {

enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float;   // scalar type, or the item type of a list
  bool isList = false;
  PlyType countType = PlyType::UChar;
};

struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> properties;

  int find(const std::string& property) const;  // index or -1
  bool hasLists() const;
  size_t recordSize() const;                    // bytes; only without lists
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::BinaryLittleEndian;
  std::vector<PlyElement> elements;
  size_t dataOffset = 0;  // first byte after "end_header\n"
  std::vector<std::string> comments;  // "comment" lines, without the keyword
};

// Parses the header at the start of `file`; throws BadInput naming the file.
PlyHeader parsePlyHeader(const FileBuffer& file);

}  // namespace sf::io
