#include "shapefactor/PopulationBody.h"
#include "measure/MeshSections.h"
#include "core/Error.h"
#include "shapefactor/BodyFile.h"
#include <algorithm>

namespace sf::shapefactor {
namespace {

const std::string kBodySuffix = ".body.ply";

}  // namespace

std::vector<Vec3> fitPoints(const BodyMesh& mesh, const Landmarks& lm, const Measurements& sizes,
                            const std::string& name) {
  std::vector<Vec3> points;
  points.reserve(mesh.vertices.size() + kExtraPointCount);
  points = mesh.vertices;
  for (const Landmark* l : {&lm.leftArmpit, &lm.rightArmpit, &lm.crotch, &lm.neck})
    points.push_back(l->position);
  for (const char* girth : kLevelNames) {
    const auto level = sizes.levels.find(girth);
    if (level == sizes.levels.end())
      throwBadInput(name, std::string("the body has no measured ") + girth + " level");
    points.emplace_back(0.f, 0.f, float(level->second));
  }
  return points;
}

std::vector<Vec3> fitPoints(const PopulationBody& body) {
  return fitPoints(body.mesh, body.landmarks, body.sizes, body.name);
}

GirthLevels levelsFromPoints(const std::vector<Vec3>& points, size_t vertexCount) {
  if (points.size() != vertexCount + kExtraPointCount)
    throw Error(ErrorKind::Internal, "point array has no level markers");
  GirthLevels levels{};
  for (int i = 0; i < kLevelCount; ++i) levels[size_t(i)] = points[vertexCount + kLandmarkCount + size_t(i)].z();
  return levels;
}

Landmarks landmarksFromPoints(const std::vector<Vec3>& points, size_t vertexCount) {
  if (points.size() != vertexCount + kExtraPointCount)
    throw Error(ErrorKind::Internal, "point array has no landmark points");
  Landmarks lm;
  Landmark* all[] = {&lm.leftArmpit, &lm.rightArmpit, &lm.crotch, &lm.neck};
  for (int i = 0; i < kLandmarkCount; ++i) {
    all[i]->position = points[vertexCount + size_t(i)];
    all[i]->confidence = 1.0;
  }
  lm.valid = true;
  return lm;
}

Measurements measureBody(const std::vector<Vec3>& vertices, const BodyMesh& layout,
                         const Landmarks& landmarks, const MeasureOptions& measure) {
  return measureMesh(vertices, layout.faces, layout.part, &landmarks, measure);
}

namespace {

bool isCarried(const std::string& size) {
  for (const char* girth : kLevelNames)
    if (size == girth) return true;
  return false;
}

// The sizes a morph can measure from its landmarks, vertices and carried levels
// alone, without the level searches of measureMesh.
bool isDirect(const std::string& size) {
  return isCarried(size) || size == "stature" || size == "crotch_height" || size == "waist_navel" ||
         size == "armpit_left_height" || size == "armpit_right_height";
}

}  // namespace

Measurements measureAtLevels(const std::vector<Vec3>& vertices, const BodyMesh& layout,
                             const Landmarks& landmarks, const GirthLevels& levels,
                             const MeasureOptions& measure, const std::vector<std::string>& wanted) {
  const bool direct = !wanted.empty() && std::all_of(wanted.begin(), wanted.end(), isDirect);
  MeasureOptions atLevels = measure;
  for (int i = 0; i < kLevelCount; ++i) atLevels.givenLevels[kLevelNames[size_t(i)]] = levels[size_t(i)];
  // measureMesh takes the carried girths at the given levels itself.
  if (!direct) return measureBody(vertices, layout, landmarks, atLevels);
  Measurements m;
  const MeshSections sections(vertices, layout.faces, layout.part, measure.armRule);
  // The quick path, as measureMesh takes them.
  const double floor = sections.lowestZ();
  m.set("stature", sections.highestZ() - floor, sections.highestZ());
  m.set("crotch_height", landmarks.crotch.position.z() - floor, landmarks.crotch.position.z());
  m.set("armpit_left_height", landmarks.leftArmpit.position.z() - floor, landmarks.leftArmpit.position.z());
  m.set("armpit_right_height", landmarks.rightArmpit.position.z() - floor, landmarks.rightArmpit.position.z());
  const double armpits =
      0.5 * (double(landmarks.leftArmpit.position.z()) + double(landmarks.rightArmpit.position.z()));
  // In float, as the measured navel point holds it.
  const double navel = float(navelLevel(landmarks.crotch.position.z(), armpits, measure));
  m.set("waist_navel", sections.girth(navel), navel);
  for (int i = 0; i < kLevelCount; ++i)
    m.set(kLevelNames[size_t(i)], sections.girth(levels[size_t(i)]), levels[size_t(i)]);
  addBustRingDeficit(measure, m);
  return m;
}

namespace {

// "dir/f001.scan.body.ply" -> "f001.scan"; "dir/large.obj" -> "large".
std::string bodyName(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  if (name.size() > kBodySuffix.size() &&
      name.compare(name.size() - kBodySuffix.size(), kBodySuffix.size(), kBodySuffix) == 0)
    return name.substr(0, name.size() - kBodySuffix.size());
  return name.substr(0, name.find_last_of('.'));
}

}  // namespace

void checkSameDensity(double density, const PopulationBody& body, const std::string& file) {
  if (body.density == density) return;
  throwBadInput(file, "the body's mass was measured at " + std::to_string(body.density) +
                          " kg/L, the other bodies' at " + std::to_string(density) + " kg/L",
                "process every body of a model with the same --density");
}

PopulationBody loadPopulationBody(const std::string& path, const MeasureOptions& measure) {
  std::optional<BodyFile> file = readBodyFile(path);
  if (!file)
    throwBadInput(path, "not a ShapeFactor body file (no body metadata, no <stem>.report.json)",
                  "run `shapefactor process` on the scan");
  PopulationBody body;
  body.name = bodyName(path);
  body.scanToBody = file->meta.fileToBody;
  body.landmarks = landmarksOf(file->meta, path);
  body.sizes = measureBodyFile(*file, path, measure);
  body.density = body.sizes.density > 0 ? body.sizes.density : measure.density;
  body.mesh = std::move(file->mesh);
  return body;
}

}  // namespace sf::shapefactor
