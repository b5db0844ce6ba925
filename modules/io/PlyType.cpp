#include "io/PlyType.h"
#include <algorithm>
#include <cmath>
#include <limits>

namespace sf::io {
namespace {
struct TypeInfo {
  const char* name;
  const char* alias;
  size_t size;
};
constexpr TypeInfo kTypes[] = {
    {"char", "int8", 1},   {"uchar", "uint8", 1}, {"short", "int16", 2},  {"ushort", "uint16", 2},
    {"int", "int32", 4},   {"uint", "uint32", 4}, {"float", "float32", 4}, {"double", "float64", 8}};

void reverseBytes(char* bytes, size_t n) { std::reverse(bytes, bytes + n); }

template <class T>
T load(const char* bytes, bool swap) {
  char buffer[sizeof(T)];
  std::memcpy(buffer, bytes, sizeof(T));
  if (swap) reverseBytes(buffer, sizeof(T));
  T value;
  std::memcpy(&value, buffer, sizeof(T));
  return value;
}

template <class T>
void store(T value, bool swap, char* out) {
  std::memcpy(out, &value, sizeof(T));
  if (swap) reverseBytes(out, sizeof(T));
}

template <class T>
T toInteger(double value) {
  if (std::isnan(value)) return 0;
  double rounded = std::round(value);
  rounded = std::clamp(rounded, static_cast<double>(std::numeric_limits<T>::min()),
                       static_cast<double>(std::numeric_limits<T>::max()));
  return static_cast<T>(rounded);
}
}  // namespace

bool parsePlyType(const std::string& name, PlyType& type) {
  for (size_t i = 0; i < std::size(kTypes); ++i) {
    if (name == kTypes[i].name || name == kTypes[i].alias) {
      type = static_cast<PlyType>(i);
      return true;
    }
  }
  return false;
}

const char* plyTypeName(PlyType type) { return kTypes[static_cast<size_t>(type)].name; }
size_t plyTypeSize(PlyType type) { return kTypes[static_cast<size_t>(type)].size; }
bool plyTypeIsInteger(PlyType type) { return type != PlyType::Float && type != PlyType::Double; }

double decodePlyValue(const char* bytes, PlyType type, bool swap) {
  switch (type) {
    case PlyType::Char: return load<int8_t>(bytes, swap);
    case PlyType::UChar: return load<uint8_t>(bytes, swap);
    case PlyType::Short: return load<int16_t>(bytes, swap);
    case PlyType::UShort: return load<uint16_t>(bytes, swap);
    case PlyType::Int: return load<int32_t>(bytes, swap);
    case PlyType::UInt: return load<uint32_t>(bytes, swap);
    case PlyType::Float: return load<float>(bytes, swap);
    case PlyType::Double: return load<double>(bytes, swap);
  }
  return 0.0;
}

void encodePlyValue(double value, PlyType type, bool swap, char* out) {
  switch (type) {
    case PlyType::Char: return store(toInteger<int8_t>(value), swap, out);
    case PlyType::UChar: return store(toInteger<uint8_t>(value), swap, out);
    case PlyType::Short: return store(toInteger<int16_t>(value), swap, out);
    case PlyType::UShort: return store(toInteger<uint16_t>(value), swap, out);
    case PlyType::Int: return store(toInteger<int32_t>(value), swap, out);
    case PlyType::UInt: return store(toInteger<uint32_t>(value), swap, out);
    case PlyType::Float: return store(static_cast<float>(value), swap, out);
    case PlyType::Double: return store(value, swap, out);
  }
}

}  // namespace sf::io
