#include "RenderFixture.h"

#include "GroundTruth.h"
#include "pipeline/Pipeline.h"
#include "pipeline/PluginManager.h"
#include "pipeline/StepRegistry.h"
#include "render/ImageCompare.h"
#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>

namespace sf::test {

namespace {

Landmark truthLandmark(const GroundTruth& gt, const char* name) {
  Landmark l;
  l.position = gt.landmarksCanonical.at(name);
  l.confidence = 1.0;
  return l;
}

}  // namespace

const TruthBody& truthBody() {
  static const TruthBody body = [] {
    const GroundTruth gt = loadGroundTruth("f001");
    TruthBody b;
    for (const Vec3& p : gt.scan.points) b.points.push_back(scanToCanonical(gt, p));
    b.parts = gt.parts;
    b.landmarks.leftArmpit = truthLandmark(gt, "armpit_left");
    b.landmarks.rightArmpit = truthLandmark(gt, "armpit_right");
    b.landmarks.crotch = truthLandmark(gt, "crotch");
    b.landmarks.valid = true;
    const PointCloud mesh = loadGroundTruthMesh("f001");
    for (const Vec3& p : mesh.points) b.meshVertices.push_back(scanToCanonical(gt, p));
    b.meshFaces = mesh.faces;
    return b;
  }();
  return body;
}

const BodyState& populationBody() {
  static const BodyState body = [] {
    StepRegistry registry;
    PluginManager::load({std::string(SF_BINARY_DIR) + "/lib/shapefactor/plugins"}, registry);
    Pipeline pipeline(registry);
    BodyState state;
    state.name = "f001";
    state.scan.sourcePath = std::string(SF_SHARED_DATA_DIR) + "/population/f001.scan.ply";
    pipeline.run(state);
    return state;
  }();
  return body;
}

render::RgbaImage checkAgainstBaseline(const std::string& name, const render::SceneBuilder& scene,
                                       render::CameraPreset camera, int width, int height) {
  render::FigureOptions options;
  options.width = width;
  options.height = height;
  options.camera = camera;
  const render::RgbaImage actual = render::renderFigure(scene, options);
  const std::string baseline = std::string(SF_TEST_SOURCE_DIR) + "/rendering/baselines/" + name + ".png";
  const char* update = std::getenv("SF_UPDATE_BASELINES");
  if (update && std::string(update) == "1") {
    render::writePng(actual, baseline);
    return actual;
  }
  if (!std::filesystem::exists(baseline)) {
    ADD_FAILURE() << "no baseline " << baseline << " (run scripts/update-baselines.sh)";
    return actual;
  }
  const render::ImageDifference d = render::compareImages(actual, render::readPng(baseline), 32);
  const bool same = d.sameSize && d.differingShare <= 0.02;
  if (!same) {
    const std::string outDir = std::string(SF_BINARY_DIR) + "/Testing/rendering";
    std::filesystem::create_directories(outDir);
    render::writePng(actual, outDir + "/" + name + ".png");
    if (d.sameSize) render::writePng(d.diff, outDir + "/" + name + ".diff.png");
    ADD_FAILURE() << name << ": " << d.differingPixels << " pixels (" << 100 * d.differingShare
                  << "%) differ from " << baseline << (d.sameSize ? "" : " (size differs)")
                  << "; output and diff in " << outDir;
  }
  return actual;
}

}  // namespace sf::test
