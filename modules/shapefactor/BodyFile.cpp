#include "shapefactor/BodyFile.h"
#include "core/Error.h"
#include "shapefactor/PopulationBody.h"

namespace sf::shapefactor {

Landmarks landmarksOf(const BodyFileMeta& meta, const std::string& file) {
  Landmarks lm;
  for (const char* name : kLandmarkNames) {
    const auto it = meta.landmarks.find(name);
    if (it == meta.landmarks.end()) throwBadInput(file, std::string("the body file has no ") + name + " landmark");
    Landmark& l = lm.at(Landmarks::indexOf(name));
    l.position = it->second;
    l.confidence = 1.0;
  }
  // A measured landmark in the file was placed by hand: the sizes resting on
  // it are taken there, as the Studio took them (measureMesh).
  for (const auto& [name, position] : meta.landmarks) {
    const size_t i = Landmarks::indexOf(name);
    if (i < Landmarks::kDetectedCount || i == Landmarks::kCount) continue;
    Landmark& l = lm.at(i);
    l.position = position;
    l.confidence = 1.0;
    l.manual = l.located = true;
  }
  lm.valid = true;
  return lm;
}

std::map<std::string, Vec3> landmarkMap(const Landmarks& landmarks) {
  std::map<std::string, Vec3> out;
  for (const char* name : kLandmarkNames) out[name] = landmarks.at(Landmarks::indexOf(name)).position;
  return out;
}

Measurements measureBodyFile(const BodyFile& body, const std::string& file, MeasureOptions options) {
  if (body.meta.density > 0) options.density = body.meta.density;
  if (body.meta.floorZ) options.floorZ = *body.meta.floorZ;
  if (body.meta.bustRingDeficit) options.bustRingDeficit = *body.meta.bustRingDeficit;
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
  meta.density = model.data().density;
  meta.bustRingDeficit = model.data().bustRingDeficit;  // as the model's sizes were taken
  writeBodyFile(path, mesh, meta);
}

}  // namespace sf::shapefactor
