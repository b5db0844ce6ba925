#include "io/PlyHeader.h"
#include "core/Error.h"
#include "io/TextCursor.h"
#include <charconv>
#include <sstream>

namespace sf::io {
namespace {

std::vector<std::string> words(std::string_view line) {
  std::vector<std::string> out;
  TextCursor cursor(line.data(), line.data() + line.size());
  std::string_view token;
  while (cursor.nextToken(token)) out.emplace_back(token);
  return out;
}

PlyType typeOrThrow(const std::string& path, const std::string& name, const std::string& what) {
  PlyType type;
  if (!parsePlyType(name, type))
    throwBadInput(path, "unsupported PLY " + what + " type '" + name + "'",
                  "supported: char uchar short ushort int uint float double");
  return type;
}

PlyEncoding parseFormat(const std::string& path, const std::vector<std::string>& w) {
  if (w.size() < 2) throwBadInput(path, "PLY 'format' line has no encoding");
  if (w[1] == "ascii") return PlyEncoding::Ascii;
  if (w[1] == "binary_little_endian") return PlyEncoding::BinaryLittleEndian;
  if (w[1] == "binary_big_endian") return PlyEncoding::BinaryBigEndian;
  throwBadInput(path, "unknown PLY encoding '" + w[1] + "'");
}

PlyElement parseElement(const std::string& path, const std::vector<std::string>& w) {
  if (w.size() != 3) throwBadInput(path, "malformed PLY 'element' line");
  PlyElement element;
  element.name = w[1];
  unsigned long long count = 0;
  auto result = std::from_chars(w[2].data(), w[2].data() + w[2].size(), count);
  if (result.ec != std::errc() || result.ptr != w[2].data() + w[2].size())
    throwBadInput(path, "PLY element '" + w[1] + "' has an invalid count '" + w[2] + "'");
  element.count = static_cast<size_t>(count);
  return element;
}

PlyProperty parseProperty(const std::string& path, const std::vector<std::string>& w) {
  PlyProperty property;
  if (w.size() == 5 && w[1] == "list") {
    property.isList = true;
    property.countType = typeOrThrow(path, w[2], "list count");
    property.type = typeOrThrow(path, w[3], "list item");
    property.name = w[4];
    if (!plyTypeIsInteger(property.countType))
      throwBadInput(path, "unsupported PLY list type: count type '" + w[2] + "' is not an integer");
    return property;
  }
  if (w.size() != 3) throwBadInput(path, "malformed PLY 'property' line");
  property.type = typeOrThrow(path, w[1], "property");
  property.name = w[2];
  return property;
}

}  // namespace

int PlyElement::find(const std::string& property) const {
  for (size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == property) return static_cast<int>(i);
  return -1;
}

bool PlyElement::hasLists() const {
  for (const auto& p : properties)
    if (p.isList) return true;
  return false;
}

size_t PlyElement::recordSize() const {
  size_t bytes = 0;
  for (const auto& p : properties) bytes += plyTypeSize(p.type);
  return bytes;
}

PlyHeader parsePlyHeader(const FileBuffer& file) {
  const std::string& path = file.path();
  std::string_view text = file.view();
  if (text.substr(0, 3) != "ply" || (text.size() > 3 && text[3] != '\n' && text[3] != '\r'))
    throwBadInput(path, "not a PLY file (it does not start with 'ply')");

  TextCursor cursor(file.data(), file.data() + file.size());
  std::string_view line;
  cursor.nextLine(line);  // "ply"
  PlyHeader header;
  bool haveFormat = false;
  while (cursor.nextLine(line)) {
    std::vector<std::string> w = words(line);
    if (!w.empty() && w[0] == "comment") {
      header.comments.push_back(commentText(line));
      continue;
    }
    if (w.empty() || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (!haveFormat) throwBadInput(path, "PLY header has no 'format' line");
      header.dataOffset = static_cast<size_t>(cursor.position() - file.data());
      return header;
    }
    if (w[0] == "format") {
      header.encoding = parseFormat(path, w);
      haveFormat = true;
    } else if (w[0] == "element") {
      header.elements.push_back(parseElement(path, w));
    } else if (w[0] == "property") {
      if (header.elements.empty()) throwBadInput(path, "PLY 'property' before any 'element'");
      header.elements.back().properties.push_back(parseProperty(path, w));
    } else {
      throwBadInput(path, "unknown PLY header line '" + std::string(line.substr(0, 60)) + "'");
    }
  }
  throwBadInput(path, "PLY header has no 'end_header' line (truncated file?)");
}

}  // namespace sf::io
