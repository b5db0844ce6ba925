#pragma once
// Internal helpers turning the project's geometry into VTK data objects.
#include "core/Types.h"
#include <vtkFloatArray.h>
#include <vtkSmartPointer.h>
#include <string>
#include <vector>

class vtkActor;
class vtkLookupTable;
class vtkPoints;
class vtkPolyData;
class vtkRenderer;

namespace sf::render {

vtkSmartPointer<vtkPoints> toVtkPoints(const std::vector<Vec3>& points);
// Copies `points` into an existing vtkPoints of the same size (no reallocation).
void copyIntoVtkPoints(const std::vector<Vec3>& points, vtkPoints* target);

// Points as one vertex cell each (fast to draw). 
vtkSmartPointer<vtkPolyData> newVertexPolyData(const std::vector<Vec3>& points);
// A triangle mesh; throws BadUsage for a face naming a missing vertex.
vtkSmartPointer<vtkPolyData> newTrianglePolyData(const std::vector<Vec3>& vertices,
                                                 const std::vector<Triangle>& faces);

vtkSmartPointer<vtkFloatArray> toFloatArray(const std::vector<float>& values, const char* name);

// Polydata with its own per-vertex normals (updateVertexNormals) -> mapper ->
// actor with Phong shading; shared by the heatmap and morph views.
vtkSmartPointer<vtkActor> newShadedMeshActor(vtkSmartPointer<vtkPolyData> mesh);
// The source polydata of an actor made by newShadedMeshActor, or null.
vtkPolyData* shadedMeshSource(vtkActor* actor);

// A vertical scalar bar at the right edge, titled `title`.
void addScalarBar(vtkRenderer* renderer, vtkLookupTable* table, const std::string& title);

// Throws BadUsage("<what> is missing") if pointer is null.
void requireInput(const void* pointer, const char* what);

}  // namespace sf::render
