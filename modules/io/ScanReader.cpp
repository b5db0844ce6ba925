#include "io/ScanReader.h"
#include "core/Error.h"
#include "io/CloudValidation.h"
#include "io/FileBuffer.h"
#include "io/ObjReader.h"
#include "io/PcdReader.h"
#include "io/PlyReader.h"
#include "io/StlReader.h"
#include "io/UnitDetection.h"
#include "io/XyzReader.h"
#include <algorithm>
#include <cctype>
#include <filesystem>

namespace sf::io {
namespace {

using Parser = PointCloud (*)(const FileBuffer&, const ReadOptions&);

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

Parser parserFor(const std::string& ext) {
  if (ext == ".ply") return parsePly;
  if (ext == ".obj") return parseObj;
  if (ext == ".stl") return parseStl;
  if (ext == ".xyz" || ext == ".csv" || ext == ".txt") return parseXyz;
  if (ext == ".pcd") return parsePcd;
  return nullptr;
}

void scaleToMillimetres(PointCloud& cloud) {
  const float scale = float(millimetresPer(cloud.sourceUnits));
  for (Vec3& p : cloud.points) p *= scale;
}

}  // namespace

bool isSupportedScanFile(const std::string& path) { return parserFor(lowerExtension(path)) != nullptr; }

PointCloud readScan(const std::string& path, const ReadOptions& opts) {
  Parser parse = parserFor(lowerExtension(path));
  if (!parse)
    throwBadInput(path, "unsupported file extension '" + lowerExtension(path) + "'",
                  "use .ply, .obj, .stl, .xyz, .csv, .txt or .pcd");
  FileBuffer file = FileBuffer::load(path);
  PointCloud cloud = parse(file, opts);
  validateCloud(cloud, path, opts);
  try {
    cloud.sourceUnits = resolveUnits(cloud.points, opts.units);
  } catch (const Error& e) {
    throw e.withFile(path);
  }
  if (cloud.sourceUnits != Units::Millimetres) scaleToMillimetres(cloud);
  cloud.sourcePath = path;
  return cloud;
}

}  // namespace sf::io
