#pragma once
// One body of the population as the fit sees it: the consistent-topology mesh
// and its landmarks in the BODY frame (mm), and its sizes measured on that mesh.
#include "core/BodyMesh.h"
#include "core/Landmarks.h"
#include "core/Measurements.h"
#include "measure/Measure.h"
#include <array>
#include <string>
#include <vector>

namespace sf::shapefactor {

// The landmarks carried by a model as extra points, in this order.
constexpr std::array<const char*, 4> kLandmarkNames = {"left_armpit", "right_armpit", "crotch",
                                                       "neck"};
constexpr int kLandmarkCount = int(kLandmarkNames.size());

// The girth levels carried through the model like the landmarks: each body
// contributes a marker point (0, 0, level) per girth, so a morph has its own
// bust, underbust, waist and hip levels (its bust point, fold, waist line and
// buttock point, morphed with the body) instead of re-searching them on an
// averaged shape, where the most anterior point is ill-defined (docs/model-file.md).
constexpr std::array<const char*, 4> kLevelNames = {"bust", "underbust", "waist", "hip"};
constexpr int kLevelCount = int(kLevelNames.size());
// Points after the mesh vertices in every fit: landmarks, then level markers.
constexpr int kExtraPointCount = kLandmarkCount + kLevelCount;
using GirthLevels = std::array<double, kLevelCount>;

struct PopulationBody {
  std::string name;            // the file stem, e.g. "f001.scan"
  BodyMesh mesh;               // body frame
  Landmarks landmarks;         // body frame
  Measurements sizes;          // measureBodyFile: what `measure` reads on the file
  Mat4d scanToBody = Mat4d::Identity();
  double density = MeasureOptions{}.density;  // kg/L its body_mass_kg was measured with
};

// Vertices followed by the landmark positions (kLandmarkNames order): the
// points the fit treats alike.
// Vertices, landmarks, then level markers (kExtraPointCount after the vertices).
// Throws BadInput when a carried girth has no level in `sizes`.
std::vector<Vec3> fitPoints(const BodyMesh& mesh, const Landmarks& landmarks, const Measurements& sizes,
                            const std::string& name);
std::vector<Vec3> fitPoints(const PopulationBody& body);
Landmarks landmarksFromPoints(const std::vector<Vec3>& points, size_t vertexCount);
GirthLevels levelsFromPoints(const std::vector<Vec3>& points, size_t vertexCount);

// Reads a body file (shapefactor/BodyFile.h) into the body frame and measures
// it as `measure` does. Throws sf::Error(BadInput) naming the file that is
// missing, malformed or not a body file.
PopulationBody loadPopulationBody(const std::string& path, const MeasureOptions& measure = bodyMeshOptions());

// A model's bodies weigh at one density (ModelData::density): throws BadInput
// naming `file` when `body` was measured with another than `density`.
void checkSameDensity(double density, const PopulationBody& body, const std::string& file);

// Measures a body-frame mesh (vertices, faces, parts) with its landmarks: one
// of this project's ring meshes (a processed body, a morph, a fit's sample),
// by default as the measure step does (bodyMeshOptions).
Measurements measureBody(const std::vector<Vec3>& vertices, const BodyMesh& layout,
                         const Landmarks& landmarks, const MeasureOptions& measure = bodyMeshOptions());

// measureBody, with the carried girths taken at the given levels (a morph's).
// If every size in `wanted` comes from the levels, landmarks and height range
// alone, only those are measured (no level searches: a few times faster).
Measurements measureAtLevels(const std::vector<Vec3>& vertices, const BodyMesh& layout,
                             const Landmarks& landmarks, const GirthLevels& levels,
                             const MeasureOptions& measure = bodyMeshOptions(), const std::vector<std::string>& wanted = {});

}  // namespace sf::shapefactor
