#include "FakeSteps.h"
#include "pipeline/StepArguments.h"

#include <gtest/gtest.h>

namespace sf {
namespace {

TEST(StepArguments, SplitsAtTheLastDotBeforeTheEquals) {
  const auto arg = splitStepArgument("--landmarks.silhouette.gain=3.5");
  ASSERT_TRUE(arg);
  EXPECT_EQ(arg->target, "landmarks.silhouette");
  EXPECT_EQ(arg->name, "gain");
  EXPECT_EQ(arg->value, "3.5");
  EXPECT_FALSE(splitStepArgument("--out=dir/x.ply"));
  EXPECT_FALSE(splitStepArgument("--json"));
  EXPECT_FALSE(splitStepArgument("scan.ply"));
  EXPECT_FALSE(splitStepArgument("--mesh.=3"));
}

TEST(StepArguments, ResolvesStepIdsAndKindsAndParsesTypes) {
  StepRegistry registry;
  registry.add(test::fakeStep("landmarks.silhouette", "landmarks"));
  registry.add(test::fakeStep("mesh.rings", "mesh"));
  Pipeline pipeline(registry);
  const auto sets = parseStepArguments(
      {"--landmarks.silhouette.gain=3", "--mesh.gain=9", "--out=x.ply", "scan.ply"}, pipeline);
  ASSERT_EQ(sets.size(), 2u);
  const ParameterSchema schema = registry.get("mesh.rings").parameters();
  EXPECT_EQ(sets.at("landmarks.silhouette").getInt(schema, "gain"), 3);
  EXPECT_EQ(sets.at("mesh.rings").getInt(schema, "gain"), 9);
}

TEST(StepArguments, BadArgumentsNameTheArgument) {
  StepRegistry registry;
  registry.add(test::fakeStep("mesh.rings", "mesh"));
  Pipeline pipeline(registry);
  for (const std::string bad : {"--mesh.gian=3", "--mesh.gain=three", "--meshes.gain=3",
                                "--slice.gain=1"}) {
    try {
      parseStepArguments({bad}, pipeline);
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& error) {
      EXPECT_EQ(error.kind(), ErrorKind::BadUsage);
      EXPECT_NE(error.message().find(bad), std::string::npos) << error.message();
    }
  }
}

}  // namespace
}  // namespace sf
