#include "FakeSteps.h"
#include "pipeline/StepRegistry.h"

#include <gtest/gtest.h>

namespace sf {
namespace {

using test::fakeStep;

TEST(StepRegistry, LooksUpByIdAndListsByKindInRegistrationOrder) {
  StepRegistry registry;
  EXPECT_TRUE(registry.add(fakeStep("landmarks.b", "landmarks")));
  EXPECT_TRUE(registry.add(fakeStep("align.pca", "align")));
  EXPECT_TRUE(registry.add(fakeStep("landmarks.a", "landmarks")));
  ASSERT_NE(registry.find("align.pca"), nullptr);
  EXPECT_EQ(registry.find("align.pca")->info().kind, "align");
  EXPECT_EQ(registry.find("nope"), nullptr);
  const auto landmarks = registry.ofKind("landmarks");
  ASSERT_EQ(landmarks.size(), 2u);
  EXPECT_EQ(landmarks[0]->info().id, "landmarks.b");
  EXPECT_EQ(landmarks[1]->info().id, "landmarks.a");
  EXPECT_TRUE(registry.ofKind("mesh").empty());
}

TEST(StepRegistry, DuplicateIdKeepsTheFirstAndRecordsIt) {
  StepRegistry registry;
  auto first = fakeStep("mesh.rings", "mesh");
  EXPECT_TRUE(registry.add(first, "a.so"));
  EXPECT_FALSE(registry.add(fakeStep("mesh.rings", "mesh"), "b.so"));
  EXPECT_EQ(registry.size(), 1u);
  EXPECT_EQ(registry.find("mesh.rings"), first.get());
  EXPECT_EQ(registry.originOf("mesh.rings"), "a.so");
  ASSERT_EQ(registry.duplicates().size(), 1u);
  EXPECT_EQ(registry.duplicates()[0].stepId, "mesh.rings");
  EXPECT_EQ(registry.duplicates()[0].keptOrigin, "a.so");
  EXPECT_EQ(registry.duplicates()[0].droppedOrigin, "b.so");
}

TEST(StepRegistry, RefusesStepsThatCannotBePlaced) {
  StepRegistry registry;
  EXPECT_THROW(registry.add(nullptr), Error);
  EXPECT_THROW(registry.add(fakeStep("", "mesh")), Error);
  EXPECT_THROW(registry.add(fakeStep("x.y", "render")), Error);
  EXPECT_EQ(registry.size(), 0u);
}

TEST(StepRegistry, GetUnknownNamesTheKnownSteps) {
  StepRegistry registry;
  registry.add(fakeStep("align.pca", "align"));
  try {
    registry.get("align.icp");
    FAIL() << "no throw";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadUsage);
    EXPECT_NE(error.message().find("align.icp"), std::string::npos);
    EXPECT_NE(error.message().find("align.pca"), std::string::npos);
  }
}

}  // namespace
}  // namespace sf
