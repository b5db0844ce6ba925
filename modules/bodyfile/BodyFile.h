#pragma once
// A body file: a consistent-topology body mesh (.ply, .obj or .stl) with its
// BodyFileMeta. PLY and OBJ hold the metadata in a header comment; STL has no
// room for it, so it goes to the sidecar FILE.stl.json. `process`, `morph`,
// `grade` and the Studio write body files; `measure`, `fit` and `render` read
// them, so every command reads the same sizes from the same body.
#include "bodyfile/BodyFileMeta.h"
#include "core/BodyMesh.h"
#include <optional>
#include <string>

namespace sf {

struct BodyFile {
  BodyMesh mesh;        // body frame, with faces, parts and the ring layout
  BodyFileMeta meta;
};

// Writes `mesh` (body frame) in the file frame of meta (vertices mapped by the
// inverse of meta.fileToBody), with the metadata; the format follows the
// extension. Atomic. Throws BadUsage for another extension.
void writeBodyFile(const std::string& path, const BodyMesh& mesh, BodyFileMeta meta);

// The body in `path`: from its metadata (embedded, or the STL sidecar), or for
// body meshes written before metadata existed, a <stem>.body.ply with its
// <stem>.report.json. nullopt when the file has neither (a scan). Throws
// BadInput naming the file when the metadata does not fit the mesh.
std::optional<BodyFile> readBodyFile(const std::string& path);

// True when readBodyFile(path) finds metadata (reads the header only).
bool isBodyFile(const std::string& path);

// The sidecar that holds an STL body file's metadata: "<path>.json".
std::string bodySidecarPath(const std::string& stlPath);

}  // namespace sf
