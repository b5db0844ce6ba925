#include "grading/SizeChart.h"
#include "core/Error.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>

namespace sf::grading {
namespace {

const std::vector<std::string> kSizes = {"bust", "waist", "hip"};
const PlausibleRanges kPlausible = {{"bust", {400, 2000}}, {"waist", {300, 2000}}, {"hip", {450, 2200}}};

SizeChart parse(const std::string& text, const ColumnMap& map = {}) {
  return parseSizeChart(text, map, kSizes, kPlausible, "chart.csv");
}

TEST(SizeChart, ColumnsNamedAfterSizesAnyDelimiterExtraColumnsIgnored) {
  for (const char* text : {"size,Bust,waist,hip,colour\nS,880,700,960,red\nM,920,740,1000,blue\n",
                           "size;bust;waist;hip;colour\nS;880;700;960;red\nM;920;740;1000;blue\n"}) {
    const SizeChart chart = parse(text);
    ASSERT_EQ(chart.rows.size(), 2u) << text;
    EXPECT_EQ(chart.idColumn, "size");
    EXPECT_EQ(chart.rows[1].id, "M");
    EXPECT_EQ(chart.rows[1].line, 3);
    EXPECT_EQ(chart.rows[1].sizes, (std::map<std::string, double>{{"bust", 920}, {"waist", 740}, {"hip", 1000}}));
    EXPECT_TRUE(chart.rows[1].problem.empty());
    EXPECT_EQ(lowerCase(chart.columnOf.at("bust")), "bust");
    EXPECT_TRUE(chart.missingSizes.empty());
  }
}

TEST(SizeChart, IdColumnIsSizeOrIdElseTheFirst) {
  EXPECT_EQ(parse("bust,id\n900,c7\n").rows[0].id, "c7");
  EXPECT_EQ(parse("name,bust\nAnna,900\n").rows[0].id, "Anna");
  EXPECT_EQ(parse("name,bust\nA/B ../x,900\n").rows[0].id, "A_B_.._x");  // safe as a file name
  EXPECT_EQ(parse("name,bust\n,900\n").rows[0].id, "line2");
}

TEST(SizeChart, BadRowsCarryTheirReasonAndTheOthersStayUsable) {
  const SizeChart chart = parse(
      "id,bust,waist,hip\n"
      "ok,900,700,1000\n"
      "missing,900,,1000\n"
      "text,900,abc,1000\n"
      "absurd,50,700,1000\n"
      "negative,900,-700,1000\n"
      "short,900\n"
      "ok,910,710,1010\n");
  ASSERT_EQ(chart.rows.size(), 7u);
  EXPECT_EQ(chart.rows[0].problem, "");
  EXPECT_EQ(chart.rows[1].problem, "missing: waist (column waist)");
  EXPECT_EQ(chart.rows[2].problem, "not a number: waist 'abc' (column waist)");
  EXPECT_EQ(chart.rows[3].problem, "implausible: bust=50 (expected 400..2000)");
  EXPECT_EQ(chart.rows[4].problem, "implausible: waist=-700 (expected 300..2000)");
  EXPECT_EQ(chart.rows[5].problem, "missing: waist (column waist)");
  EXPECT_EQ(chart.rows[6].problem, "duplicate id: ok (first on line 2)");
  EXPECT_EQ(chart.rows[6].id, "ok-line8");  // its outputs do not overwrite the first's
}

TEST(SizeChart, AnsurColumnsMapToSizesAndUnknownTargetsAreListed) {
  const SizeChart chart = parse(
      "SubjectId;chestcircumference;waistcircumference;buttockcircumference;weightkg;stature\n"
      "10037;922;850;1011;815;1560\n", ColumnMap::ansur());
  ASSERT_EQ(chart.rows.size(), 1u);
  EXPECT_EQ(chart.rows[0].id, "10037");
  // The model has bust, waist, hip: waist_navel, body_mass_kg and stature are not its sizes.
  EXPECT_EQ(chart.rows[0].sizes, (std::map<std::string, double>{{"bust", 922}, {"hip", 1011}}));
  EXPECT_EQ(chart.ignoredColumns,
            (std::vector<std::string>{"waistcircumference", "weightkg", "stature"}));
  EXPECT_EQ(chart.missingSizes, (std::vector<std::string>{"waist"}));
}

TEST(SizeChart, AnsurWeightIsInTenthsOfAKilogram) {
  const SizeChart chart = parseSizeChart("SubjectId,weightkg,stature\n1,815,1600\n", ColumnMap::ansur(),
                                         {"body_mass_kg", "stature"}, {});
  EXPECT_DOUBLE_EQ(chart.rows[0].sizes.at("body_mass_kg"), 81.5);
  EXPECT_DOUBLE_EQ(chart.rows[0].sizes.at("stature"), 1600);
}

TEST(SizeChart, SemicolonTablesMayUseADecimalComma) {
  const SizeChart chart = parse("id;bust;hip\nA;900,5;1000\n");
  EXPECT_DOUBLE_EQ(chart.rows[0].sizes.at("bust"), 900.5);
  EXPECT_EQ(parse("id,bust,hip\nA,\"900,5\",1000\n").rows[0].problem, "not a number: bust '900,5' (column bust)");
}

TEST(SizeChart, MapFileWithNamesAndScales) {
  const std::string path = ::testing::TempDir() + "/grading-map.json";
  std::ofstream(path) << R"({"Brustumfang": "bust", "Hueftumfang_cm": {"size": "hip", "scale": 10}})";
  const SizeChart chart = parse("Kunde,Brustumfang,Hueftumfang_cm\nK1,900,100.5\n", ColumnMap::fromSpec(path));
  EXPECT_EQ(chart.rows[0].sizes, (std::map<std::string, double>{{"bust", 900}, {"hip", 1005}}));
  std::ofstream(path) << R"({"Brustumfang": 3})";
  EXPECT_THROW(ColumnMap::fromJson(path), Error);
  std::ofstream(path) << "not json";
  EXPECT_THROW(ColumnMap::fromJson(path), Error);
  EXPECT_THROW(ColumnMap::fromJson(path + ".missing"), Error);
  std::filesystem::remove(path);
}

TEST(SizeChart, TablesWithoutRowsOrUsableColumnsAreRefused) {
  auto kindOf = [](const std::string& text) {
    try {
      parse(text);
    } catch (const Error& e) {
      return e.kind();
    }
    return ErrorKind::Internal;
  };
  EXPECT_EQ(kindOf("id,bust\n"), ErrorKind::BadInput);
  EXPECT_EQ(kindOf(""), ErrorKind::BadInput);
  EXPECT_EQ(kindOf("id,colour\n1,red\n"), ErrorKind::BadInput);
}

}  // namespace
}  // namespace sf::grading
