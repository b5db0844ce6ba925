#include "FakeSteps.h"

#include <gtest/gtest.h>

namespace sf {
namespace {

using test::FakeStep;

Error runAndCatch(const Step& step, BodyState& state, const ParameterSet& params = {}) {
  try {
    step.run(state, params);
  } catch (const Error& error) {
    return error;
  }
  ADD_FAILURE() << "run() did not throw";
  return Error(ErrorKind::Internal, "no error");
}

TEST(Step, RunExecutesAndRecordsWallTime) {
  FakeStep step("slice.slow", "slice", FakeStep::Failure::None, 30);
  BodyState state;
  ParameterSet params;
  params.set("gain", 4);
  step.run(state, params);
  ASSERT_EQ(state.warnings.size(), 1u);
  EXPECT_EQ(state.warnings[0], "slice.slow gain=4");
  ASSERT_EQ(state.timingsMs.count("slice.slow"), 1u);
  EXPECT_GE(state.timingsMs["slice.slow"], 25.0);
  EXPECT_LT(state.timingsMs["slice.slow"], 5000.0);
}

TEST(Step, InvalidParametersStopBeforeExecute) {
  FakeStep step("slice.a", "slice");
  BodyState state;
  ParameterSet params;
  params.set("gain", 11);
  const Error error = runAndCatch(step, state, params);
  EXPECT_EQ(error.kind(), ErrorKind::BadUsage);
  EXPECT_EQ(error.step(), "slice.a");
  EXPECT_TRUE(state.warnings.empty());
  EXPECT_EQ(state.timingsMs.count("slice.a"), 0u);
}

TEST(Step, MissingInputIsReportedWithTheStep) {
  FakeStep step("segment.x", "segment", FakeStep::Failure::MissingInput);
  BodyState state;
  const Error error = runAndCatch(step, state);
  EXPECT_EQ(error.kind(), ErrorKind::BadUsage);
  EXPECT_EQ(error.message(), "segment.x: needs landmarks");
}

TEST(Step, SfErrorKeepsKindAndFileAndGainsTheStep) {
  FakeStep step("align.pca", "align", FakeStep::Failure::SfError);
  BodyState state;
  const Error error = runAndCatch(step, state);
  EXPECT_EQ(error.kind(), ErrorKind::BadInput);
  EXPECT_EQ(error.exitCode(), 3);
  EXPECT_EQ(error.message(), "scan.ply: align.pca: no points above the floor");
}

TEST(Step, OtherExceptionsBecomeInternalErrors) {
  FakeStep step("mesh.rings", "mesh", FakeStep::Failure::StdException);
  BodyState state;
  const Error error = runAndCatch(step, state);
  EXPECT_EQ(error.kind(), ErrorKind::Internal);
  EXPECT_EQ(error.message(), "mesh.rings: vector too long");
}

TEST(Step, PipelineKindsAreInDataFlowOrder) {
  const std::vector<std::string> expected = {"load",  "clean",    "align", "landmarks", "segment",
                                             "slice", "resample", "mesh",  "measure"};
  EXPECT_EQ(pipelineKinds(), expected);
}

}  // namespace
}  // namespace sf
