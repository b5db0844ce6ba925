#pragma once
// The scalar types of the PLY format, their sizes, names and byte decoding.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace sf::io {

enum class PlyType : uint8_t { Char, UChar, Short, UShort, Int, UInt, Float, Double };

// Parses "char"/"int8", "uchar"/"uint8", ... "double"/"float64"; false if unknown.
bool parsePlyType(const std::string& name, PlyType& type);
// The canonical (PLY 1.0) name: "char", "uchar", ..., "double".
const char* plyTypeName(PlyType type);
size_t plyTypeSize(PlyType type);
bool plyTypeIsInteger(PlyType type);

// Decodes one value of `type` at `bytes`; `swap` reverses the byte order.
double decodePlyValue(const char* bytes, PlyType type, bool swap);
// Encodes `value` (rounded and clamped for integer types) into `out`.
void encodePlyValue(double value, PlyType type, bool swap, char* out);

}  // namespace sf::io
