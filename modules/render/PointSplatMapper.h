#pragma once
// The mapper of the cloud's points. Under Mesa llvmpipe (no GPU) a frame of
// the 320k GL points of a dense scan costs 35-80 ms, most of it llvmpipe's
// per-point setup and its rasterizer threads. This mapper projects and
// depth-tests the points itself on the CPU's cores (a few ms) and hands GL one
// rectangle textured with the resulting colour and depth: the fragment shader
// writes gl_FragDepth, so landmark glyphs, other actors and the eye-dome
// lighting compose with the points as with GL points. Every point of the
// input is drawn (as a square of the actor's point size, unlit), in every
// frame. Hardware selection (picking) falls back to VTK's GL points. The
// renderer's eye-dome lighting (render/EyeDomeLighting.h) shades them here.
// The same image and drawer serve MovingMeshMapper's CPU-drawn meshes.
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

class vtkOpenGLBufferObject;
class vtkOpenGLVertexArrayObject;
class vtkTextureObject;

namespace sf::render {

struct EyeDome;

// The CPU half: a depth-tested image of points (or triangles), in the
// viewport's pixels. Each thread writes only its own bands of rows.
class PointSplatter {
public:
  // The nearest point per pixel: depth (0..1, as GL's window z) in the high
  // 32 bits, RGBA in the low ones: one min keeps both (ties: the smaller
  // colour, whatever the order).
  static constexpr uint64_t kEmpty = ~uint64_t(0);
  // A key's depth (its high 32 bits as the float they are).
  static float keyDepth(uint64_t key) {
    const uint32_t bits = uint32_t(key >> 32);
    float depth;
    std::memcpy(&depth, &bits, sizeof depth);
    return depth;
  }

  struct Rect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels [x0, x1) x [y0, y1)
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
  };

  // Projects points (xyz, world) by `worldToClip` (row-major 4x4, clip = M p)
  // into a width x height viewport; pointSize pixels a side. rgba: one per
  // point, or null for `uniformRgba`. Points outside the view volume are
  // dropped, as GL clips them.
  void splat(const float* xyz, size_t count, const uint32_t* rgba, uint32_t uniformRgba,
             const double worldToClip[16], int width, int height, int pointSize);

  // Phong shading of a triangle mesh under VTK's single headlight, as VTK's
  // shaders compute it for that light (the normal's view-space z: diffuse
  // max(0, z), specular max(0, z)^power), colours premultiplied by the
  // property's coefficients; unculled back faces are lit from behind (VTK's
  // two-sided lighting).
  struct MeshShading {
    std::array<float, 3> ambient{}, diffuse{}, specular{};
    float specularPower = 1.f;
    float opacity = 1.f;
    bool cullBack = false, cullFront = false;
  };

  // Rasterizes triangles (vertex indices into xyz and normals, world frame)
  // into the same depth-tested image as splat (the pixels whose centres a
  // triangle covers; depth and normal interpolated linearly on the screen).
  // worldToView: the camera's view transform (row-major 4x4, rigid).
  void splatTriangles(const float* xyz, const float* normals, size_t vertexCount, const uint32_t* triangles,
                      size_t triangleCount, const double worldToClip[16], const double worldToView[16],
                      const MeshShading& shading, int width, int height);

  // The pixels the last splat covered (empty when no point is in view).
  const Rect& covered() const { return covered_; }

  // The tiles the last splat wrote in (kTileRows rows, one thread's band, by
  // kTileColumns columns of the viewport; row-major, tilesAcross() a row).
  static constexpr int kTileRows = 8, kTileColumns = 16;
  const std::vector<uint8_t>& tiles() const { return tiles_; }
  int tilesAcross() const { return tilesAcross_; }

  // The image in place: pixel (x, y) at keys()[y * width() + x], kEmpty where
  // no point is; drawn as it is, then cleared with clearCovered().
  uint64_t* keys() { return pixels_; }
  int width() const { return width_; }
  void clearCovered();

  // Copies the covered pixels out (row-major, covered().width() a row; depth
  // 1 where no point) and clears them for the next splat.
  void takeCovered(std::vector<uint32_t>& rgba, std::vector<float>& depth);

private:
  static constexpr size_t kMaxThreads = 16;
  uint64_t* pixels_ = nullptr;  // the rendering thread's buffer, kEmpty between splats
  int width_ = 0, height_ = 0;
  Rect covered_;
  std::vector<uint8_t> tiles_;
  int tilesAcross_ = 0;
  std::vector<uint8_t> rowOwner_;  // the thread that writes each row
  // Per vertex of the last splatTriangles: window x, y, depth, unused; the view normal, unused.
  static constexpr size_t kVertexFloats = 8;
  std::vector<float> screen_;
  std::vector<uint16_t> triangleOwners_;  // per triangle: a bit per thread whose rows it touches
  static constexpr size_t kShadeSteps = 4096;
  std::vector<uint32_t> shades_;  // colour per step of the normal's z (splatTriangles)
  const std::vector<uint32_t>& shadingTable(const MeshShading& shading);

  size_t prepare(int width, int height);  // buffer and row owners; returns the thread count
  void mergeBoxes(const std::array<Rect, 16>& boxes, size_t threads);
};

// Draws a splatter's covered pixels into the frame being rendered: uploads
// its keys as they are (RGBA and depth bits) into a viewport-sized texture
// (allocated once per size: fresh textures every frame cost Mesa fresh
// pages), draws the covered tiles with a fragment shader that writes their
// colour and depth, and clears the splatter; with `eyeDome`, the colours
// are shaded by the depth first (render/EyeDomeLighting.h).
class SplatDrawer {
public:
  SplatDrawer();
  ~SplatDrawer();
  // False when its shaders do not compile on this OpenGL (then and after:
  // the mappers draw with VTK's GL instead).
  bool draw(vtkRenderer* renderer, PointSplatter& splatter, const int viewport[4],
            const EyeDome* eyeDome = nullptr);
  bool usable() const { return !failed_; }
  void release(vtkWindow* window);

private:
  std::vector<float> distances_;  // the eye-dome shading's scratch
  std::vector<float> vertices_;   // the covered tiles' triangles
  vtkSmartPointer<vtkOpenGLVertexArrayObject> vertexArray_;
  vtkSmartPointer<vtkOpenGLBufferObject> vertexBuffer_;
  vtkSmartPointer<vtkTextureObject> keyTexture_;
  std::array<int, 2> textureSize_{0, 0};
  bool failed_ = false;
};

// The viewport VTK set for the renderer being drawn (x, y, width, height).
void currentViewport(vtkRenderer* renderer, int viewport[4]);

// The camera's world-to-clip matrix (with the actor's) and view matrix, as VTK's shaders use them.
void cameraMatrices(vtkRenderer* renderer, vtkActor* actor, double worldToClip[16], double worldToView[16]);

class PointSplatMapper : public vtkOpenGLPolyDataMapper {
public:
  static PointSplatMapper* New();
  vtkTypeMacro(PointSplatMapper, vtkOpenGLPolyDataMapper);
  void RenderPiece(vtkRenderer* renderer, vtkActor* actor) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  bool drewOnCpu() const { return drewOnCpu_; }  // the last frame: the splatter or VTK's GL points

protected:
  PointSplatMapper();
  ~PointSplatMapper() override;
  // The points' bounds (cached by vtkPoints; the cloud view shares its points
  // between rebuilds): VTK's walk over the vertex cells cost milliseconds.
  void ComputeBounds() override;

private:
  const uint32_t* pointColours(vtkActor* actor, uint32_t& uniform);

  bool drewOnCpu_ = false;
  PointSplatter splatter_;
  SplatDrawer drawer_;
  std::vector<uint32_t> colours_;  // per point, from the mapper's scalars
  vtkMTimeType coloursTime_ = 0;
};

}  // namespace sf::render
