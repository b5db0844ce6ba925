#include "FakeSteps.h"
#include "pipeline/Pipeline.h"
#include "pipeline/PipelineCancelled.h"

#include <gtest/gtest.h>

namespace sf {
namespace {

using test::fakeStep;
using test::FakeStep;

// One fake step per kind; each appends "<id> gain=<n>" to state.warnings.
StepRegistry fullRegistry() {
  StepRegistry registry;
  for (const std::string& kind : pipelineKinds()) registry.add(fakeStep(kind + ".one", kind));
  registry.add(fakeStep("landmarks.two", "landmarks"));
  return registry;
}

std::vector<std::string> ranSteps(const BodyState& state) {
  std::vector<std::string> ids;
  for (const std::string& line : state.warnings) ids.push_back(line.substr(0, line.find(' ')));
  return ids;
}

TEST(Pipeline, RunsEveryKindInOrderWithDefaultSteps) {
  const StepRegistry registry = fullRegistry();
  Pipeline pipeline(registry);
  BodyState state;
  pipeline.run(state);
  const std::vector<std::string> expected = {"load.one",    "clean.one", "align.one",    "landmarks.one",
                                             "segment.one", "slice.one", "resample.one", "mesh.one",
                                             "measure.one"};
  EXPECT_EQ(ranSteps(state), expected);
  EXPECT_EQ(state.timingsMs.size(), 9u);
}

TEST(Pipeline, ChosenStepAndItsParametersAreUsed) {
  const StepRegistry registry = fullRegistry();
  Pipeline pipeline(registry);
  pipeline.choose("landmarks", "landmarks.two");
  ParameterSet params;
  params.set("gain", 7);
  pipeline.setParameters("landmarks.two", params);
  BodyState state;
  pipeline.run(state, "landmarks", "landmarks");
  ASSERT_EQ(state.warnings.size(), 1u);
  EXPECT_EQ(state.warnings[0], "landmarks.two gain=7");
}

TEST(Pipeline, ChooseRejectsUnknownStepsAndWrongKinds) {
  const StepRegistry registry = fullRegistry();
  Pipeline pipeline(registry);
  EXPECT_THROW(pipeline.choose("landmarks", "landmarks.three"), Error);
  EXPECT_THROW(pipeline.choose("landmarks", "mesh.one"), Error);
  EXPECT_THROW(pipeline.choose("render", "mesh.one"), Error);
}

TEST(Pipeline, RunsFromAndToAKind) {
  const StepRegistry registry = fullRegistry();
  Pipeline pipeline(registry);
  BodyState state;
  pipeline.run(state, "segment", "resample");
  const std::vector<std::string> expected = {"segment.one", "slice.one", "resample.one"};
  EXPECT_EQ(ranSteps(state), expected);
  EXPECT_THROW(pipeline.run(state, "mesh", "align"), Error);
  EXPECT_THROW(pipeline.run(state, "scan"), Error);
}

TEST(Pipeline, ProgressSeesEachStepAndCanCancel) {
  const StepRegistry registry = fullRegistry();
  Pipeline pipeline(registry);
  BodyState state;
  std::vector<std::string> seen;
  auto stopBeforeSlice = [&](const std::string& kind, int index, int total) {
    seen.push_back(kind + " " + std::to_string(index) + "/" + std::to_string(total));
    return kind != "slice";
  };
  try {
    pipeline.run(state, {}, {}, stopBeforeSlice);
    FAIL() << "not cancelled";
  } catch (const PipelineCancelled& cancelled) {
    EXPECT_EQ(cancelled.kind(), "slice");
  }
  ASSERT_EQ(seen.size(), 6u);
  EXPECT_EQ(seen.front(), "load 0/9");
  EXPECT_EQ(seen.back(), "slice 5/9");
  EXPECT_EQ(ranSteps(state).size(), 5u);  // load..segment ran, slice did not
}

TEST(Pipeline, MissingKindFailsBeforeAnyStepRuns) {
  StepRegistry registry;
  registry.add(fakeStep("load.one", "load"));
  Pipeline pipeline(registry);
  BodyState state;
  try {
    pipeline.run(state);
    FAIL() << "no throw";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::BadUsage);
    EXPECT_NE(error.message().find("no clean step"), std::string::npos) << error.message();
  }
  EXPECT_TRUE(state.warnings.empty());
}

TEST(Pipeline, StepErrorPropagatesWithTheStepNamed) {
  StepRegistry registry;
  registry.add(fakeStep("load.one", "load"));
  registry.add(fakeStep("clean.one", "clean"));
  registry.add(fakeStep("align.bad", "align", FakeStep::Failure::SfError));
  Pipeline pipeline(registry);
  BodyState state;
  try {
    pipeline.run(state, "load", "align");
    FAIL() << "no throw";
  } catch (const Error& error) {
    EXPECT_EQ(error.step(), "align.bad");
    EXPECT_EQ(error.kind(), ErrorKind::BadInput);
  }
}

}  // namespace
}  // namespace sf
