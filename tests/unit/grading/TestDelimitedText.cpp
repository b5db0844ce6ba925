#include "grading/DelimitedText.h"
#include <gtest/gtest.h>
#include <clocale>

namespace sf::grading {
namespace {

TEST(DelimitedText, DelimiterIsGuessedFromTheHeaderLine) {
  EXPECT_EQ(detectDelimiter("id;bust;hip\n1;900;1000\n"), ';');
  EXPECT_EQ(detectDelimiter("id,bust,hip\n1,900,1000\n"), ',');
  EXPECT_EQ(detectDelimiter("id\tbust\n1\t900\n"), '\t');
  EXPECT_EQ(detectDelimiter("\"a;b\",bust\n"), ',');  // delimiters inside quotes do not count
  EXPECT_EQ(detectDelimiter("size\nS\n"), ',');       // one column
}

TEST(DelimitedText, QuotedFieldsKeepDelimitersQuotesAndLineBreaks) {
  const auto records = splitRecords("id,note\n\"a,1\",\"say \"\"hi\"\"\"\n\"two\nlines\",x\n", ',');
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[1].fields, (std::vector<std::string>{"a,1", "say \"hi\""}));
  EXPECT_EQ(records[2].fields, (std::vector<std::string>{"two\nlines", "x"}));
  EXPECT_EQ(records[2].line, 3);
}

TEST(DelimitedText, CrlfByteOrderMarkBlanksAndBlankLines) {
  const auto records = splitRecords("\xEF\xBB\xBFid ; bust\r\n\r\n 7 ; 900 \r\n;\r\n8;950", ';');
  ASSERT_EQ(records.size(), 3u);  // the blank line and the line of empty fields are skipped
  EXPECT_EQ(records[0].fields, (std::vector<std::string>{"id", "bust"}));
  EXPECT_EQ(records[1].fields, (std::vector<std::string>{"7", "900"}));
  EXPECT_EQ(records[1].line, 3);
  EXPECT_EQ(records[2].fields, (std::vector<std::string>{"8", "950"}));  // no final newline
}

TEST(DelimitedText, QuotingForOutputRoundTrips) {
  const std::string field = "missing: bust, \"twice\"";
  const auto records = splitRecords("x," + quoteField(field) + "\n", ',');
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].fields[1], field);
  EXPECT_EQ(quoteField("ok"), "ok");
}

TEST(DelimitedText, NumbersIgnoreTheProcessLocale) {
  const std::string before = std::setlocale(LC_NUMERIC, nullptr);
  std::setlocale(LC_NUMERIC, "de_DE.UTF-8");  // may not exist; then the C locale stays
  EXPECT_EQ(formatFixed(812.3456, 3), "812.346");
  EXPECT_EQ(parseNumber("812.5").value_or(0), 812.5);
  std::setlocale(LC_NUMERIC, before.c_str());
  EXPECT_FALSE(parseNumber("12abc"));
  EXPECT_FALSE(parseNumber(""));
  EXPECT_FALSE(parseNumber("nan"));
  EXPECT_FALSE(parseNumber("1e999"));
  EXPECT_EQ(parseNumber(" 1e3 ").value_or(0), 1000.0);
}

}  // namespace
}  // namespace sf::grading
