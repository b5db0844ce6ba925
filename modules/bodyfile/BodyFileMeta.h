#pragma once
// What a body file carries besides its mesh, so that measuring the file gives
// the same numbers as the command that wrote it (docs/file-formats.md "Body
// files"): the mesh layout, the file's frame, the landmarks, the girth levels
// and the sizes taken on the scan rather than the mesh. Encoded as one line of
// JSON behind the marker "shapefactor-body" (a PLY or OBJ header comment, or
// the whole of an STL file's sidecar).
#include "core/Types.h"
#include <array>
#include <map>
#include <optional>
#include <string>

namespace sf {

struct BodyFileMeta {
  Mat4d fileToBody = Mat4d::Identity();    // file frame -> body frame (a scan's scan_to_body)
  int rays = 0;
  std::array<int, kPartCount> ringsPerPart{};
  std::map<std::string, Vec3> landmarks;   // body frame, mm
  std::map<std::string, double> levels;    // girth -> height of its section, body frame, mm
  std::map<std::string, double> fromScan;  // sizes taken on the scan points, mm
  double density = 0;                      // kg/L of body_mass_kg; 0: the default
  // Body-frame z of the floor plane the heights were taken from (the clean
  // step found one; MeasureOptions::floorZ); none: the body's lowest point.
  std::optional<double> floorZ;
  // mm the bust girth adds to the mesh's (MeasureOptions::bustRingDeficit);
  // none: files written before it travelled, read with the default.
  std::optional<double> bustRingDeficit;
};

constexpr const char* kBodyMetaMarker = "shapefactor-body";

// "shapefactor-body {...}" on one line.
std::string encodeBodyMeta(const BodyFileMeta& meta);
// The metadata in `line` if it starts with the marker; nullopt otherwise.
// Throws BadInput naming `file` when the marker is there but the JSON is not
// a valid record (counts, finite numbers, a rigid frame).
std::optional<BodyFileMeta> decodeBodyMeta(const std::string& line, const std::string& file);

}  // namespace sf
