#include "grading/DelimitedText.h"
#include <array>
#include <cmath>
#include <locale>
#include <sstream>

namespace sf::grading {
namespace {

std::string_view withoutByteOrderMark(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

std::string trimmed(const std::string& s) {
  const size_t first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

bool blank(const TextRecord& record) {
  for (const std::string& f : record.fields)
    if (!f.empty()) return false;
  return true;
}

}  // namespace

char detectDelimiter(std::string_view text) {
  text = withoutByteOrderMark(text);
  const std::array<char, 3> candidates = {';', ',', '\t'};
  std::array<int, 3> counts{};
  bool quoted = false;
  for (char c : text) {
    if (c == '"') quoted = !quoted;
    if (!quoted && (c == '\n' || c == '\r')) break;
    for (size_t i = 0; i < candidates.size(); ++i) counts[i] += !quoted && c == candidates[i];
  }
  size_t best = 1;  // ',' on a tie or with no delimiter at all
  for (size_t i = 0; i < candidates.size(); ++i)
    if (counts[i] > counts[best]) best = i;
  return candidates[best];
}

std::vector<TextRecord> splitRecords(std::string_view text, char delimiter) {
  text = withoutByteOrderMark(text);
  std::vector<TextRecord> records;
  TextRecord record{1, {}};
  std::string field;
  bool quoted = false, wasQuoted = false;
  int line = 1;
  auto endField = [&] {
    record.fields.push_back(wasQuoted ? field : trimmed(field));
    field.clear();
    wasQuoted = false;
  };
  auto endRecord = [&] {
    endField();
    if (!blank(record)) records.push_back(std::move(record));
    record = TextRecord{line, {}};
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c, line += c == '\n';
    } else if (c == '"' && trimmed(field).empty()) {
      quoted = wasQuoted = true;
      field.clear();
    } else if (c == delimiter) {
      endField();
    } else if (c == '\n') {
      ++line;
      endRecord();
    } else if (c != '\r' && !wasQuoted) {  // CRLF; text after a closing quote is dropped
      field += c;
    }
  }
  if (!field.empty() || wasQuoted || !record.fields.empty()) endRecord();
  return records;
}

std::string quoteField(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string out = "\"";
  for (char c : field) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string formatFixed(double value, int decimals) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

std::optional<double> parseNumber(const std::string& text) {
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  double value = 0;
  in >> value;
  if (text.empty() || in.fail() || !(in >> std::ws).eof() || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace sf::grading
