#include "io/TextCursor.h"
#include <charconv>

namespace sf::io {
namespace {
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

template <class T>
bool parseWhole(std::string_view token, T& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}
}  // namespace

bool TextCursor::nextToken(std::string_view& token) {
  while (pos_ < end_ && isSpace(*pos_)) ++pos_;
  if (pos_ == end_) return false;
  const char* start = pos_;
  while (pos_ < end_ && !isSpace(*pos_)) ++pos_;
  token = std::string_view(start, static_cast<size_t>(pos_ - start));
  return true;
}

bool TextCursor::nextLine(std::string_view& line) {
  if (pos_ == end_) return false;
  const char* start = pos_;
  while (pos_ < end_ && *pos_ != '\n') ++pos_;
  const char* stop = pos_;
  if (pos_ < end_) ++pos_;  // consume '\n'
  if (stop > start && stop[-1] == '\r') --stop;
  line = std::string_view(start, static_cast<size_t>(stop - start));
  return true;
}

bool TextCursor::atEndIgnoringWhitespace() {
  while (pos_ < end_ && isSpace(*pos_)) ++pos_;
  return pos_ == end_;
}

bool parseNumber(std::string_view token, double& value) { return parseWhole(token, value); }
bool parseNumber(std::string_view token, float& value) { return parseWhole(token, value); }

bool looksBinary(std::string_view head) {
  for (char c : head) {
    auto u = static_cast<unsigned char>(c);
    if (u == 0 || (u < 8) || (u > 13 && u < 32 && u != 27)) return true;
  }
  return false;
}

std::string commentText(std::string_view line) {
  const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  size_t begin = 0;
  while (begin < line.size() && isSpace(line[begin])) ++begin;
  if (begin < line.size() && line[begin] == '#') ++begin;
  else
    while (begin < line.size() && !isSpace(line[begin])) ++begin;  // the keyword
  while (begin < line.size() && isSpace(line[begin])) ++begin;
  size_t end = line.size();
  while (end > begin && isSpace(line[end - 1])) --end;
  return std::string(line.substr(begin, end - begin));
}

}  // namespace sf::io
