#pragma once
// Per-vertex normals of a triangle mesh, written into the polydata's own
// normals array (created on the first call, reused afterwards). Used instead
// of a normals filter so that moving the vertices (live morphing) costs one
// pass over the faces and no new arrays: the mapper then re-uploads only the
// changed vertex buffer.
class vtkPolyData;

namespace sf::render {

// Area-weighted vertex normals (sum of the face cross products, normalised);
// a vertex without a face of non-zero area gets +Z. Only triangles are read.
void updateVertexNormals(vtkPolyData* mesh);

// Six times the signed volume enclosed by the triangles (sum of v0 . (v1 x v2)):
// positive for a closed mesh wound outwards, negative if wound inwards.
double signedVolume6(vtkPolyData* mesh);

}  // namespace sf::render
