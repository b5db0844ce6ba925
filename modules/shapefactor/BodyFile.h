#pragma once
// Writing a morphed body as a mesh file (PLY with the part per vertex, OBJ or
// STL), atomically, by the extension of the path.
// Temporary minimal version (grading branch): the lead's version, which also
// embeds the morph's carried levels and landmarks, replaces it.
#include "shapefactor/Model.h"
#include <string>

namespace sf::shapefactor {

// Throws BadUsage for an extension other than .ply, .obj, .stl.
void writeMorphFile(const std::string& path, const Model& model, const MorphedBody& body);

}  // namespace sf::shapefactor
