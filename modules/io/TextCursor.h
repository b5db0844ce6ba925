#pragma once
// Whitespace-separated tokens over an in-memory text, with locale-independent
// number parsing (std::from_chars), for the ASCII readers.
#include <cstddef>
#include <string>
#include <string_view>

namespace sf::io {

class TextCursor {
public:
  TextCursor(const char* begin, const char* end) : pos_(begin), end_(end) {}

  // The next token separated by spaces, tabs, CR or LF; false at the end.
  bool nextToken(std::string_view& token);
  // The next line without its line ending; false at the end.
  bool nextLine(std::string_view& line);
  // True if only whitespace remains.
  bool atEndIgnoringWhitespace();
  size_t remaining() const { return static_cast<size_t>(end_ - pos_); }
  const char* position() const { return pos_; }

private:
  const char* pos_;
  const char* end_;
};

// Parses the whole token as a number ("nan" and "inf" are accepted so the
// validator can report them); a leading '+' is allowed.
bool parseNumber(std::string_view token, double& value);
bool parseNumber(std::string_view token, float& value);

// The text of a comment line ("comment text" in PLY, "# text" in OBJ): the
// keyword and the white space round the text removed.
std::string commentText(std::string_view line);

// True for bytes that never occur in a text file (NUL and most controls).
bool looksBinary(std::string_view head);

}  // namespace sf::io
