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

struct PopulationBody {
  std::string name;            // the file stem, e.g. "f001.scan"
  BodyMesh mesh;               // body frame
  Landmarks landmarks;         // body frame
  Measurements sizes;          // measureMesh on `mesh` (see docs/model-file.md)
  Measurements reportSizes;    // as written in the report (for reference only)
  Mat4d scanToBody = Mat4d::Identity();
};

// Vertices followed by the landmark positions (kLandmarkNames order): the
// points the fit treats alike.
std::vector<Vec3> fitPoints(const BodyMesh& mesh, const Landmarks& landmarks);
Landmarks landmarksFromPoints(const std::vector<Vec3>& points, size_t vertexCount);

// "<dir>/<stem>.report.json" for "<dir>/<stem>.body.ply".
std::string reportPathFor(const std::string& bodyPly);

// Reads <stem>.body.ply (scan frame) and its sibling report.json, maps both to
// the body frame with the report's scan_to_body and measures the mesh. Throws
// sf::Error(BadInput) naming the file that is missing or malformed.
PopulationBody loadPopulationBody(const std::string& bodyPly, const MeasureOptions& measure = {});

// Measures a body-frame mesh (vertices, faces, parts) with its landmarks.
Measurements measureBody(const std::vector<Vec3>& vertices, const BodyMesh& layout,
                         const Landmarks& landmarks, const MeasureOptions& measure = {});

}  // namespace sf::shapefactor
