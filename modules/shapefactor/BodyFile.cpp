#include "shapefactor/BodyFile.h"
#include "core/Error.h"
#include "io/ObjWriter.h"
#include "io/PlyWriter.h"
#include "io/StlWriter.h"
#include <cctype>

namespace sf::shapefactor {
namespace {

std::string lowerExtension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

void writeMorphFile(const std::string& path, const Model& model, const MorphedBody& body) {
  PointCloud cloud;
  cloud.points = body.vertices;
  cloud.faces = model.referenceMesh().faces;
  const std::string ext = lowerExtension(path);
  if (ext == "ply") {
    const std::vector<uint8_t>& part = model.referenceMesh().part;
    cloud.extra["part"] = std::vector<float>(part.begin(), part.end());
    cloud.extraTypes["part"] = "uchar";
    io::writePly(path, cloud);
  } else if (ext == "obj") {
    io::writeObj(path, cloud);
  } else if (ext == "stl") {
    io::writeStl(path, cloud);
  } else {
    throwBadUsage("a body is written as .ply, .obj or .stl, not '" + path + "'");
  }
}

}  // namespace sf::shapefactor
