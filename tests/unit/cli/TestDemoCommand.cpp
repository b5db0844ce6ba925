// What a newcomer sees first (issue 14): `shapefactor demo` finds its own
// phantoms within the pipeline's figures, its morph lines print what
// `shapefactor measure` reads on the written files, and it ends with one line
// saying what to open next.
#include "CliRunner.h"
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <cmath>
#include <map>
#include <sstream>

namespace sf::test {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The summary table: body -> size -> found minus true (mm).
std::map<std::string, std::map<std::string, double>> summary(const std::vector<std::string>& out) {
  std::map<std::string, std::map<std::string, double>> table;
  std::vector<std::string> columns;
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i].rfind("  body ", 0) == 0) {
      std::istringstream head(out[i]);
      std::string word;
      head >> word;  // "body"
      while (head >> word) columns.push_back(word);
    } else if (!columns.empty() && out[i].rfind("  phantom", 0) == 0) {
      std::istringstream row(out[i]);
      std::string body;
      row >> body;
      for (const std::string& c : columns) row >> table[body][c];
    } else if (!columns.empty() && !table.empty()) {
      break;
    }
  }
  return table;
}

TEST(DemoCommand, FindsItsPhantomsAndPrintsWhatMeasureReads) {
  QTemporaryDir dir;
  const QString out = dir.filePath("demo");
  const CliResult demo = runCli({"demo", "--out", out}, {}, 600000);
  ASSERT_EQ(demo.exitCode, 0) << demo.out << demo.err;
  const std::vector<std::string> text = lines(demo.out);

  const auto table = summary(text);
  ASSERT_EQ(table.size(), 8u) << demo.out;
  const std::map<std::string, double> limit = {{"stature", 3},   {"bust", 9}, {"underbust", 9},
                                               {"waist", 9},     {"hip", 9},  {"crotch_height", 5}};
  for (const auto& [body, sizes] : table)
    for (const auto& [size, diff] : sizes) EXPECT_LE(std::abs(diff), limit.at(size)) << body << " " << size;

  int morphs = 0;
  for (const std::string& line : text) {
    const size_t colon = line.find(".obj:");
    if (colon == std::string::npos) continue;
    const std::string file = line.substr(2, colon + 4 - 2);
    const CliResult measure = runCli({"measure", QString::fromStdString(file), "--json"});
    ASSERT_EQ(measure.exitCode, 0) << measure.err;
    const QJsonObject m = QJsonDocument::fromJson(QByteArray::fromStdString(measure.out))
                              .object().value("measurements").toObject();
    std::istringstream fields(line.substr(colon + 5));
    std::string size, arrow;
    double requested = 0, printed = 0;
    while (fields >> size >> requested >> arrow >> printed) {
      ASSERT_TRUE(m.contains(QString::fromStdString(size))) << file << " " << size;
      EXPECT_NEAR(m.value(QString::fromStdString(size)).toDouble(), printed, 0.06) << file << " " << size;
    }
    ++morphs;
  }
  EXPECT_EQ(morphs, 3) << demo.out;
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back().rfind("Next: ", 0), 0u) << text.back();
}

}  // namespace
}  // namespace sf::test
