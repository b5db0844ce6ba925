#pragma once
// Test helper: one body of the ground-truth population (../shared/data/population)
// mapped to the canonical (body) frame, with its true sizes and landmarks.
#include "core/Landmarks.h"
#include "core/Types.h"
#include <map>
#include <string>
#include <vector>

namespace sf::test {

struct GroundTruthBody {
  std::string id;
  std::vector<Vec3> vertices;      // clean mesh, canonical frame, mm
  std::vector<Triangle> faces;
  std::vector<uint8_t> vertexPart;
  std::vector<Vec3> scanPoints;    // scan cloud, canonical frame, mm
  std::vector<uint8_t> scanParts;
  std::map<std::string, double> sizes;    // measurements_mm
  std::map<std::string, double> heights;  // measurement_heights_mm
  Landmarks landmarks;
  std::map<std::string, Vec3> truthPoints;  // landmarks.canonical_mm (navel, bust_point, ...)
};

std::string populationDir();
bool populationAvailable();
// Loads fNNN (mesh always, scan only when withScan).
GroundTruthBody loadGroundTruthBody(const std::string& id, bool withScan = false);

}  // namespace sf::test
