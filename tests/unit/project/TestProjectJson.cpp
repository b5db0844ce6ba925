#include "ProjectTestSteps.h"
#include "core/Error.h"
#include "project/ProjectJson.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>

namespace sf::project {
namespace {

class ProjectJsonTest : public ::testing::Test {
protected:
  StudioProject sample() const {
    StudioProject project;
    project.scans.push_back({"scans/a b/f001.ply", {{"neck", Vec3(1.5f, -2.f, 1500.f)}}});
    project.scans.push_back({"../other/f002.xyz", {}});
    project.steps["slice"] = "slice.test";
    ParameterSet set;
    set.set("rays", 128);
    set.set("spacing", 0.7);  // not exact in binary: must survive the text round trip
    set.set("smooth", false);
    set.set("method", std::string("exact"));
    set.set("label", std::string("ä \"quoted\""));
    project.parameters["slice.test"] = set;
    project.current = 1;
    return project;
  }

  // Expects parsing `json` to fail with BadInput naming the file and saying `what`.
  void expectBadInput(const std::string& json, const std::string& what) const {
    try {
      parseProject(json, "p.sfproj", registry_);
      FAIL() << "expected an error about " << what;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_EQ(e.file(), "p.sfproj");
      EXPECT_NE(e.reason().find(what), std::string::npos) << e.reason();
    }
  }
  static std::string withParameters(const std::string& values) {
    return R"({"format":"shapefactor-studio-project","version":1,"parameters":{"slice.test":)" +
           values + "}}";
  }

  const StepRegistry registry_ = test::schemaStepRegistry();
};

TEST_F(ProjectJsonTest, RoundTripKeepsScansStepsParametersAndLandmarks) {
  const StudioProject back = parseProject(projectToJson(sample()), "p.sfproj", registry_);
  ASSERT_EQ(back.scans.size(), 2u);
  EXPECT_EQ(back.scans[0].path, "scans/a b/f001.ply");
  EXPECT_EQ(back.scans[0].manualLandmarks.at("neck"), Vec3(1.5f, -2.f, 1500.f));
  EXPECT_TRUE(back.scans[1].manualLandmarks.empty());
  EXPECT_EQ(back.steps, sample().steps);
  EXPECT_EQ(back.parameters.at("slice.test").values(), sample().parameters.at("slice.test").values());
  EXPECT_EQ(back.current, 1);
}

TEST_F(ProjectJsonTest, NotJsonNamesTheByte) {
  expectBadInput("{\"format\": ", "not valid JSON");
  expectBadInput("[1, 2]", "not a JSON object");
  expectBadInput("", "not valid JSON");
}

TEST_F(ProjectJsonTest, OtherFormatOrNewerVersionIsRefused) {
  expectBadInput(R"({"format":"shapefactor-model","format_version":1})", "not a ShapeFactor studio project");
  expectBadInput(R"({"format":"shapefactor-studio-project","version":2})", "newer studio (version 2)");
}

TEST_F(ProjectJsonTest, UnknownStepOrStepOfAnotherKindIsRefused) {
  expectBadInput(R"({"format":"shapefactor-studio-project","steps":{"landmarks":"no.such.step"}})",
                 "step 'no.such.step' is not offered by any loaded plugin");
  expectBadInput(R"({"format":"shapefactor-studio-project","steps":{"landmarks":"slice.test"}})",
                 "step 'slice.test' is not a 'landmarks' step");
  expectBadInput(R"({"format":"shapefactor-studio-project","parameters":{"x.y":{}}})",
                 "parameters for unknown step 'x.y'");
}

TEST_F(ProjectJsonTest, BadParameterValuesAreRefusedWithTheReason) {
  EXPECT_EQ(std::get<int>(parseProject(withParameters(R"({"rays":7})"), "p", registry_)
                              .parameters.at("slice.test").values().at("rays")),
            7);
  expectBadInput(withParameters(R"({"rays":1000})"), "rays");
  expectBadInput(withParameters(R"({"rays":2.5})"), "not an integer");
  expectBadInput(withParameters(R"({"rays":1e300})"), "not an integer");
  expectBadInput(withParameters(R"({"spacing":"wide"})"), "not a number");
  expectBadInput(withParameters(R"({"smooth":3})"), "not a boolean");
  expectBadInput(withParameters(R"({"method":"slow"})"), "method");
  expectBadInput(withParameters(R"({"gain":1})"), "slice.test has no parameter 'gain'");
}

TEST_F(ProjectJsonTest, ScanWithoutPathOrLandmarkWithoutNumbersIsRefused) {
  expectBadInput(R"({"format":"shapefactor-studio-project","scans":[{"manual_landmarks":{}}]})",
                 "scan 1 has no \"path\"");
  expectBadInput(R"({"format":"shapefactor-studio-project",
                     "scans":[{"path":"a.ply","manual_landmarks":{"neck":[1,2]}}]})",
                 "landmark 'neck' needs [x, y, z] numbers");
  expectBadInput(R"({"format":"shapefactor-studio-project",
                     "scans":[{"path":"a.ply","manual_landmarks":{"neck":[1,"2",3]}}]})",
                 "landmark 'neck' needs [x, y, z] numbers");
  // fuzz_project: a finite double beyond float range was accepted, then saved
  // as inf, which the saved project could not load again.
  expectBadInput(R"({"format":"shapefactor-studio-project",
                     "scans":[{"path":"a.ply","manual_landmarks":{"neck":[1.5,1e300,800]}}]})",
                 "landmark 'neck' needs [x, y, z] numbers");
}

// The fuzz_project seeds (scripts/make-fuzz-seeds.py) must stay valid projects.
TEST_F(ProjectJsonTest, FuzzSeedsAreValidProjects) {
  namespace fs = std::filesystem;
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SF_TEST_SOURCE_DIR) / "fuzz/corpus/project")) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string json{std::istreambuf_iterator<char>(in), {}};
    EXPECT_NO_THROW(parseProject(json, entry.path().string(), registry_)) << entry.path();
    ++seeds;
  }
  EXPECT_GE(seeds, 2);
}

}  // namespace
}  // namespace sf::project
