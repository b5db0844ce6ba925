#pragma once
// The mapper of a triangle mesh whose vertices move while its faces stay (the
// morph slider, the heatmap): VTK 9.1's mapper rebuilt the index buffer of
// the 270k triangles on every frame a vertex moved, and took the mesh's
// bounds by walking every cell (with a thread pool of its own). This one
// keeps the index buffer while the cells are unchanged and takes the bounds
// of the points (every vertex of the meshes shown is used by a face).
// Under VTK's single headlight an opaque, unlit-by-scalars mesh (the morph,
// the size-run line-up) is drawn by the CPU (PointSplatter::splatTriangles):
// llvmpipe spent about 85 % of a morph frame rasterizing and shading the
// triangles (docs/performance.md). Anything else goes to VTK's GL path.
#include "render/PointSplatMapper.h"

#include <vtkOpenGLPolyDataMapper.h>

#include <cstdint>
#include <vector>

namespace sf::render {

class MovingMeshMapper : public vtkOpenGLPolyDataMapper {
public:
  static MovingMeshMapper* New();
  vtkTypeMacro(MovingMeshMapper, vtkOpenGLPolyDataMapper);

protected:
  MovingMeshMapper() = default;
  void ComputeBounds() override;
  void BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) override;

public:
  void RenderPiece(vtkRenderer* renderer, vtkActor* actor) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  bool drewOnCpu() const { return drewOnCpu_; }  // the last frame: the CPU path or VTK's GL one

private:
  bool drewOnCpu_ = false;
  bool drawnByCpu(vtkRenderer* renderer, vtkActor* actor);
  bool updateTriangles(vtkPolyData* poly);

  PointSplatter splatter_;
  SplatDrawer drawer_;
  std::vector<uint32_t> triangles_;
  vtkMTimeType trianglesTime_ = 0;

  // What the index buffer depends on: the cell arrays and how they are drawn.
  struct IndexState {
    vtkMTimeType cells[4] = {0, 0, 0, 0};
    int representation = -1;
    bool edges = false, vertices = false;
    bool operator==(const IndexState& o) const;
  };
  IndexState built_;
  bool haveBuilt_ = false;
};

}  // namespace sf::render
