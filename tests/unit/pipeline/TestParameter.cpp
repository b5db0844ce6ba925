#include "core/Error.h"
#include "pipeline/Parameter.h"

#include <gtest/gtest.h>

namespace sf {
namespace {

ParameterSchema schema() {
  ParameterSpec threshold{"threshold_mm", ParameterType::Double, 2.0, 0.5, 10.0, "mm",
                          "Slab thickness.", {}};
  ParameterSpec rays{"rays", ParameterType::Int, 72, 8, 360, "", "Rays per ring.", {}};
  ParameterSpec smooth{"smooth", ParameterType::Bool, true, 0, 0, "", "Smooth rings.", {}};
  ParameterSpec method{"method", ParameterType::Choice, std::string("hull"), 0, 0, "",
                       "Girth method.", {"hull", "polygon"}};
  ParameterSpec label{"label", ParameterType::String, std::string(""), 0, 0, "", "Tag.", {}};
  ParameterSpec free{"bias", ParameterType::Double, 0.0, 0, 0, "mm", "Unbounded.", {}};
  return {threshold, rays, smooth, method, label, free};
}

// The message a user sees for a bad value.
std::string validationMessage(const ParameterSet& set) {
  try {
    set.validate(schema(), "slice.slabs");
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadUsage);
    EXPECT_EQ(error.step(), "slice.slabs");
    return error.message();
  }
  return "";
}

TEST(Parameter, GettersFallBackToSchemaDefaults) {
  ParameterSet set;
  EXPECT_DOUBLE_EQ(set.getDouble(schema(), "threshold_mm"), 2.0);
  EXPECT_EQ(set.getInt(schema(), "rays"), 72);
  EXPECT_TRUE(set.getBool(schema(), "smooth"));
  EXPECT_EQ(set.getString(schema(), "method"), "hull");
}

TEST(Parameter, GettersReturnSetValues) {
  ParameterSet set;
  set.set("threshold_mm", 4.5);
  set.set("rays", 36);
  set.set("method", std::string("polygon"));
  EXPECT_DOUBLE_EQ(set.getDouble(schema(), "threshold_mm"), 4.5);
  EXPECT_EQ(set.getInt(schema(), "rays"), 36);
  EXPECT_EQ(set.getString(schema(), "method"), "polygon");
}

TEST(Parameter, GetterRejectsUnknownNameAndWrongType) {
  ParameterSet set;
  EXPECT_THROW(set.getDouble(schema(), "nope"), Error);
  EXPECT_THROW(set.getBool(schema(), "rays"), Error);
  set.set("rays", std::string("many"));
  EXPECT_THROW(set.getInt(schema(), "rays"), Error);
}

TEST(Parameter, ValidAcceptsGoodValuesAndIntForDouble) {
  ParameterSet set;
  set.set("threshold_mm", 3);  // an int where a double is expected is fine
  set.set("bias", -1e9);       // min == max: unbounded
  set.set("label", std::string("anything"));
  EXPECT_NO_THROW(set.validate(schema(), "slice.slabs"));
}

TEST(Parameter, ValidateNamesStepParameterAndProblem) {
  ParameterSet unknown;
  unknown.set("thresold_mm", 1.0);
  const std::string unknownText = validationMessage(unknown);
  EXPECT_NE(unknownText.find("slice.slabs"), std::string::npos) << unknownText;
  EXPECT_NE(unknownText.find("unknown parameter 'thresold_mm'"), std::string::npos) << unknownText;

  ParameterSet wrongType;
  wrongType.set("rays", 7.5);
  EXPECT_NE(validationMessage(wrongType).find("'rays' must be of type int, got double"), std::string::npos);

  ParameterSet outOfRange;
  outOfRange.set("threshold_mm", 0.1);
  const std::string rangeText = validationMessage(outOfRange);
  EXPECT_NE(rangeText.find("out of range [0.5, 10] mm"), std::string::npos) << rangeText;

  ParameterSet badChoice;
  badChoice.set("method", std::string("spline"));
  EXPECT_NE(validationMessage(badChoice).find("not one of hull|polygon"), std::string::npos);
}

TEST(Parameter, RangeBoundsAreInclusive) {
  ParameterSet set;
  set.set("rays", 8);
  set.set("threshold_mm", 10.0);
  EXPECT_NO_THROW(set.validate(schema(), "s"));
  set.set("rays", 361);
  EXPECT_THROW(set.validate(schema(), "s"), Error);
}

TEST(Parameter, ParseFollowsTheSpecType) {
  const ParameterSchema s = schema();
  EXPECT_EQ(std::get<double>(parseParameterValue(s[0], "2.5")), 2.5);
  EXPECT_EQ(std::get<int>(parseParameterValue(s[1], "-3")), -3);
  EXPECT_EQ(std::get<bool>(parseParameterValue(s[2], "off")), false);
  EXPECT_EQ(std::get<std::string>(parseParameterValue(s[3], "polygon")), "polygon");
  EXPECT_THROW(parseParameterValue(s[0], "2.5mm"), Error);
  EXPECT_THROW(parseParameterValue(s[0], "nan"), Error);
  EXPECT_THROW(parseParameterValue(s[1], "3.0"), Error);
  EXPECT_THROW(parseParameterValue(s[1], "99999999999"), Error);
  EXPECT_THROW(parseParameterValue(s[2], "maybe"), Error);
  EXPECT_THROW(parseParameterValue(s[3], "spline"), Error);
}

TEST(Parameter, FormatRoundTrips) {
  EXPECT_EQ(formatParameterValue(0.1), "0.1");
  EXPECT_EQ(formatParameterValue(2.0), "2");
  EXPECT_EQ(formatParameterValue(72), "72");
  EXPECT_EQ(formatParameterValue(true), "true");
  EXPECT_EQ(formatParameterValue(std::string("hull")), "hull");
  const double tricky = 1.0 / 3.0;
  const ParameterSpec spec = schema()[5];
  EXPECT_EQ(std::get<double>(parseParameterValue(spec, formatParameterValue(tricky))), tricky);
}

}  // namespace
}  // namespace sf
