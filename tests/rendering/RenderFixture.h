#pragma once
// Shared inputs and checks of the image-baseline tests: one population body
// (ground truth, so the cloud, heatmap and morph baselines do not move when
// the pipeline improves; only the contours need the pipeline's rings), and the
// F3D-style baseline comparison.
#include "core/Landmarks.h"
#include "pipeline/BodyState.h"
#include "render/FigureExport.h"
#include "render/RgbaImage.h"
#include <string>

namespace sf::test {

// f001's ground truth in the body (canonical) frame, cached.
struct TruthBody {
  std::vector<Vec3> points;         // the scan
  std::vector<uint8_t> parts;       // true part per point
  Landmarks landmarks;
  std::vector<Vec3> meshVertices;   // the clean mesh
  std::vector<Triangle> meshFaces;
};
const TruthBody& truthBody();

// f001 through every step (the real plugins of this build), cached.
const BodyState& populationBody();

// The figure size of the body baselines (the size-run figures are landscape).
constexpr int kBaselineWidth = 400, kBaselineHeight = 600;

// Renders at the baseline size and compares with baselines/<name>.png (channel
// tolerance 32, at most 2% pixels differing). On failure writes <name>.png and
// <name>.diff.png into SF_BINARY_DIR/Testing/rendering and fails the test.
// With SF_UPDATE_BASELINES=1 in the environment it writes the baseline instead.
render::RgbaImage checkAgainstBaseline(const std::string& name, const render::SceneBuilder& scene,
                                       render::CameraPreset camera = render::CameraPreset::Front,
                                       int width = kBaselineWidth, int height = kBaselineHeight);

}  // namespace sf::test
