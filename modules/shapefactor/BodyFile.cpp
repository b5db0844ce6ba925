#include "shapefactor/BodyFile.h"
#include "core/Error.h"
#include "shapefactor/PopulationBody.h"

namespace sf::shapefactor {
namespace {

std::array<Landmark*, kLandmarkCount> fields(Landmarks& lm) {
  return {&lm.leftArmpit, &lm.rightArmpit, &lm.crotch, &lm.neck};
}

}  // namespace

Landmarks landmarksOf(const BodyFileMeta& meta, const std::string& file) {
  Landmarks lm;
  const auto all = fields(lm);
  for (int i = 0; i < kLandmarkCount; ++i) {
    const auto it = meta.landmarks.find(kLandmarkNames[size_t(i)]);
    if (it == meta.landmarks.end())
      throwBadInput(file, std::string("the body file has no ") + kLandmarkNames[size_t(i)] + " landmark");
    all[size_t(i)]->position = it->second;
    all[size_t(i)]->confidence = 1.0;
  }
  lm.valid = true;
  return lm;
}

std::map<std::string, Vec3> landmarkMap(const Landmarks& landmarks) {
  Landmarks copy = landmarks;
  const auto all = fields(copy);
  std::map<std::string, Vec3> out;
  for (int i = 0; i < kLandmarkCount; ++i) out[kLandmarkNames[size_t(i)]] = all[size_t(i)]->position;
  return out;
}

Measurements measureBodyFile(const BodyFile& body, const std::string& file, MeasureOptions options) {
  if (body.meta.density > 0) options.density = body.meta.density;
  const Landmarks landmarks = landmarksOf(body.meta, file);
  GirthLevels levels{};
  bool carried = true;
  for (int i = 0; i < kLevelCount; ++i) {
    const auto it = body.meta.levels.find(kLevelNames[size_t(i)]);
    if (it == body.meta.levels.end()) carried = false;
    else levels[size_t(i)] = it->second;
  }
  Measurements m;
  try {
    m = carried ? measureAtLevels(body.mesh.vertices, body.mesh, landmarks, levels, options)
                : measureBody(body.mesh.vertices, body.mesh, landmarks, options);
  } catch (const Error& e) {
    throw e.withFile(file);
  }
  for (const auto& [name, value] : body.meta.fromScan) {
    m.values[name] = value;
    m.fromScan.insert(name);
  }
  return m;
}

void writeMorphFile(const std::string& path, const Model& model, const MorphedBody& body) {
  BodyMesh mesh = model.referenceMesh();
  mesh.vertices = body.vertices;
  BodyFileMeta meta;
  meta.landmarks = landmarkMap(body.landmarks);
  for (int i = 0; i < kLevelCount; ++i) meta.levels[kLevelNames[size_t(i)]] = body.levels[size_t(i)];
  writeBodyFile(path, mesh, meta);
}

}  // namespace sf::shapefactor
