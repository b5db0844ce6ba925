#include "core/Error.h"
#include "pipeline/OptionBindings.h"

#include <gtest/gtest.h>

namespace sf {
namespace {

enum class Method { Hull, Polygon };

struct Inner {
  double biasMm = -1.5;
};

struct TapeOptions {
  float slabMm = 2.5f;
  int rays = 72;
  size_t maxPoints = 1000;
  bool smooth = true;
  Method method = Method::Polygon;
  std::string label = "tape";
  Inner inner;
};

OptionBindings<TapeOptions> bindings(TapeOptions defaults = {}) {
  OptionBindings<TapeOptions> b(defaults);
  b.number("slab_mm", &TapeOptions::slabMm, 0.5, 10, "mm", "Slab thickness")
      .number("rays", &TapeOptions::rays, 8, 360, "", "Rays per ring")
      .number("max_points", &TapeOptions::maxPoints, 1, 1e9, "points", "Most points")
      .flag("smooth", &TapeOptions::smooth, "Smooth rings")
      .choice("method", &TapeOptions::method, {{"hull", Method::Hull}, {"polygon", Method::Polygon}},
              "Girth method")
      .text("label", &TapeOptions::label, "Tag")
      .number("bias_mm", [](TapeOptions& o) -> double& { return o.inner.biasMm; }, 0, 0, "mm", "Unbounded");
  return b;
}

const ParameterSpec& spec(const ParameterSchema& schema, const std::string& name) {
  for (const ParameterSpec& s : schema)
    if (s.name == name) return s;
  throw std::runtime_error("no parameter " + name);
}

TEST(OptionBindings, TheSchemaTakesItsTypesAndDefaultsFromTheOptions) {
  const ParameterSchema schema = bindings().schema();
  ASSERT_EQ(schema.size(), 7u);
  EXPECT_EQ(schema[0].name, "slab_mm");  // in the order bound
  EXPECT_EQ(spec(schema, "slab_mm").type, ParameterType::Double);
  EXPECT_EQ(std::get<double>(spec(schema, "slab_mm").defaultValue), 2.5);
  EXPECT_EQ(spec(schema, "slab_mm").unit, "mm");
  EXPECT_EQ(spec(schema, "slab_mm").maximum, 10);
  EXPECT_EQ(spec(schema, "rays").type, ParameterType::Int);
  EXPECT_EQ(std::get<int>(spec(schema, "rays").defaultValue), 72);
  EXPECT_EQ(spec(schema, "max_points").type, ParameterType::Int);
  EXPECT_EQ(std::get<bool>(spec(schema, "smooth").defaultValue), true);
  EXPECT_EQ(spec(schema, "method").type, ParameterType::Choice);
  EXPECT_EQ(spec(schema, "method").choices, (std::vector<std::string>{"hull", "polygon"}));
  EXPECT_EQ(std::get<std::string>(spec(schema, "method").defaultValue), "polygon");
  EXPECT_EQ(std::get<std::string>(spec(schema, "label").defaultValue), "tape");
  EXPECT_EQ(std::get<double>(spec(schema, "bias_mm").defaultValue), -1.5);
}

TEST(OptionBindings, DefaultsOfOtherOptionsGiveTheSchemasDefaults) {
  TapeOptions other;
  other.rays = 36;
  other.method = Method::Hull;
  const ParameterSchema schema = bindings(other).schema();
  EXPECT_EQ(std::get<int>(spec(schema, "rays").defaultValue), 36);
  EXPECT_EQ(std::get<std::string>(spec(schema, "method").defaultValue), "hull");
}

TEST(OptionBindings, AnEmptySetGivesTheDefaultOptions) {
  const TapeOptions o = bindings().options(ParameterSet());
  EXPECT_EQ(o.slabMm, 2.5f);
  EXPECT_EQ(o.rays, 72);
  EXPECT_EQ(o.method, Method::Polygon);
  EXPECT_EQ(o.inner.biasMm, -1.5);
}

TEST(OptionBindings, EverySetValueReachesItsOption) {
  ParameterSet set;
  set.set("slab_mm", 4.25);
  set.set("rays", 144);
  set.set("max_points", 70000);
  set.set("smooth", false);
  set.set("method", std::string("hull"));
  set.set("label", std::string("left"));
  set.set("bias_mm", 3);  // an int for a double parameter, as a project file may hold it
  const OptionBindings<TapeOptions> b = bindings();
  set.validate(b.schema(), "tape.test");
  const TapeOptions o = b.options(set);
  EXPECT_EQ(o.slabMm, 4.25f);
  EXPECT_EQ(o.rays, 144);
  EXPECT_EQ(o.maxPoints, 70000u);
  EXPECT_FALSE(o.smooth);
  EXPECT_EQ(o.method, Method::Hull);
  EXPECT_EQ(o.label, "left");
  EXPECT_EQ(o.inner.biasMm, 3.0);
}

TEST(OptionBindings, AValueOfTheWrongTypeIsAUsageErrorNotACrash) {
  ParameterSet set;
  set.set("rays", std::string("many"));
  try {
    bindings().options(set);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadUsage);
    EXPECT_NE(error.message().find("rays"), std::string::npos) << error.message();
  }
}

}  // namespace
}  // namespace sf
