#pragma once
// Delimited text tables (CSV with ',' or ';', or tab-separated): the
// delimiter guessed from the header line, fields split with RFC 4180 quoting
// ("a ""quoted"" field", delimiters and line breaks inside quotes), CRLF and a
// UTF-8 byte-order mark accepted.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sf::grading {

struct TextRecord {
  int line = 0;                     // 1-based line the record starts on
  std::vector<std::string> fields;  // unquoted, surrounding blanks removed
};

// The most frequent of ';', ',' and tab outside quotes on the first line
// (',' when there is none: a one-column table).
char detectDelimiter(std::string_view text);

// Every record of `text`; blank lines are skipped.
std::vector<TextRecord> splitRecords(std::string_view text, char delimiter);

// `field` quoted for a ','-separated file when it needs to be.
std::string quoteField(const std::string& field);

// Numbers in the C locale whatever the process locale is ('.' decimal point).
std::string formatFixed(double value, int decimals);
// The whole of `text` as a finite number, else nullopt.
std::optional<double> parseNumber(const std::string& text);

}  // namespace sf::grading
