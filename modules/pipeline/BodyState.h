#pragma once
// Everything known about one body as it moves through the pipeline. Each step
// reads the fields it needs and fills its own; nothing else is shared.
#include "core/BodyFrame.h"
#include "core/BodyMesh.h"
#include "core/ContourStack.h"
#include "core/Landmarks.h"
#include "core/Measurements.h"
#include "core/PartLabels.h"
#include "core/PointCloud.h"
#include "core/RingStack.h"
#include "core/ScanCleaning.h"
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sf {

struct BodyState {
  std::string name;                    // scan stem, for messages and outputs
  PointCloud scan;                     // as loaded, in mm, scan frame; after clean: the body only
  // A mesh scan is loaded as samples spread by area (io/SurfaceSampler): per
  // vertex of the file, the sample standing for it (to give results per
  // vertex, e.g. the .parts file). Empty when the file's points are the scan.
  std::vector<uint32_t> sampleOfInputVertex;
  std::optional<ScanCleaning> cleaning;  // what clean removed from the loaded scan
  std::vector<Vec3> bodyPoints;        // scan points in the body frame (after align)
  std::optional<BodyFrame> frame;
  std::optional<Landmarks> landmarks;
  std::optional<PartLabels> labels;
  std::optional<ContourStack> contours;
  std::optional<RingStack> rings;
  std::optional<BodyMesh> mesh;        // body frame
  std::optional<Measurements> measurements;

  std::vector<std::string> warnings;   // shown to the user, stored in the report
  std::map<std::string, double> timingsMs;  // step id -> wall time
};

// Body-frame z of the floor plane the clean step found (align puts it at
// z = 0), which heights are taken from; none without a floor.
inline std::optional<double> floorHeight(const BodyState& s) {
  return s.cleaning && s.cleaning->floor ? std::optional<double>(0.0) : std::nullopt;
}

}  // namespace sf
