#include "render/PointSplatMapper.h"

#include "render/EyeDomeLighting.h"
#include "core/ParallelFor.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

namespace sf::render {

namespace {

// The covered tiles (rectangles in viewport pixels, two triangles each); the
// textures are the viewport's size, one texel a pixel.
const char* kVertexShader = R"(//VTK::System::Dec
in vec2 pixelIn;
out vec2 pixel;
uniform vec2 viewportSize;
void main() {
  gl_Position = vec4(pixelIn / viewportSize * 2.0 - 1.0, 0.0, 1.0);
  pixel = pixelIn;
}
)";

// The texel is the splatter's key: RGBA in the low 32 bits, the depth's
// float bits in the high ones (>= 1.0's, or all ones: no point there, the
// scene behind shows through).
const char* kFragmentShader = R"(//VTK::System::Dec
#extension GL_ARB_shader_bit_encoding : require
in vec2 pixel;
uniform usampler2D keys;
//VTK::Output::Dec
void main() {
  uvec2 key = texelFetch(keys, ivec2(floor(pixel)), 0).rg;
  if (key.g >= 0x3f800000u) discard;
  gl_FragData[0] = vec4(uvec4(key.r, key.r >> 8u, key.r >> 16u, key.r >> 24u) & 0xffu) / 255.0;
  gl_FragDepth = uintBitsToFloat(key.g);
}
)";

// Calls run(first, end) for each run [first, end) of set flags in row[0, count).
template <class Run>
void forEachRun(const uint8_t* row, size_t count, Run&& run) {
  for (size_t x = 0; x < count;) {
    if (!row[x]) {
      ++x;
      continue;
    }
    const size_t first = x;
    while (x < count && row[x]) ++x;
    run(first, x);
  }
}

// Two triangles (x, y pairs, viewport pixels) per run of written tiles in a
// row of tiles: llvmpipe's shading of the whole covered rectangle was a
// quarter of a morph frame, and a body fills about half of its bounding box.
void tileTriangles(const PointSplatter& splatter, int width, int height, std::vector<float>& vertices) {
  const std::vector<uint8_t>& tiles = splatter.tiles();
  const int across = splatter.tilesAcross(), rows = across ? int(tiles.size()) / across : 0;
  vertices.clear();
  for (int ty = 0; ty < rows; ++ty)
    forEachRun(&tiles[size_t(ty) * size_t(across)], size_t(across), [&](size_t first, size_t end) {
      const float x0 = float(int(first) * PointSplatter::kTileColumns);
      const float x1 = float(std::min(int(end) * PointSplatter::kTileColumns, width));
      const float y0 = float(ty * PointSplatter::kTileRows);
      const float y1 = float(std::min((ty + 1) * PointSplatter::kTileRows, height));
      vertices.insert(vertices.end(), {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1});
    });
}

uint32_t floatBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

// Rows in bands of 8, dealt round the threads.
size_t bandOf(int row, size_t threads) { return size_t(row >> 3) % threads; }

uint32_t packRgba(const double rgb[3], double opacity) {
  const auto byte = [](double v) { return uint32_t(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); };
  return byte(rgb[0]) | byte(rgb[1]) << 8 | byte(rgb[2]) << 16 | byte(opacity) << 24;
}

// One depth buffer per rendering thread, shared by its splatters (each
// leaves it empty): the Studio makes new mappers on every rebuild of a view,
// and a fresh 8 MB buffer each time cost a page fault per 4 kB.
struct PixelBuffer {
  std::unique_ptr<uint64_t[]> pixels;
  size_t size = 0;
};

PixelBuffer& threadPixels() {
  thread_local PixelBuffer buffer;
  return buffer;
}

uint64_t* emptyPixels(size_t count) {
  PixelBuffer& buffer = threadPixels();
  if (buffer.size < count) {
    buffer.pixels = std::make_unique<uint64_t[]>(count);
    std::fill_n(buffer.pixels.get(), count, PointSplatter::kEmpty);
    buffer.size = count;
  }
  return buffer.pixels.get();
}

// Large figures (up to 16384 pixels a side) keep no buffer after their frame.
void releaseLargePixels() {
  constexpr size_t kKeptPixels = size_t(4096) * 4096;
  if (threadPixels().size > kKeptPixels) threadPixels() = {};
}

}  // namespace

void PointSplatter::splat(const float* xyz, size_t count, const uint32_t* rgba, uint32_t uniformRgba,
                          const double worldToClip[16], int width, int height, int pointSize) {
  covered_ = {};
  if (width <= 0 || height <= 0 || count == 0) return;
  const size_t threads = prepare(width, height);
  float m[16];
  for (int k = 0; k < 16; ++k) m[k] = float(worldToClip[k]);
  const int size = std::max(pointSize, 1);
  const float corner = 0.5f - 0.5f * float(size);  // first covered pixel: floor(centre + corner)
  // Each thread projects every point but writes only its own bands of rows:
  // no two threads touch a pixel, so no atomic operations (a locked
  // compare-exchange per pixel cost more than the projection) and the same
  // image whatever the number of threads.
  std::array<Rect, kMaxThreads> boxes;
  uint64_t* pixels = pixels_;
  const uint8_t* owner = rowOwner_.data();
  uint8_t* tiles = tiles_.data();
  const size_t across = size_t(tilesAcross_);
  parallelFor(threads, [&](size_t thread) {
    Rect box{width, height, 0, 0};
    for (size_t i = 0; i < count; ++i) {
      const float x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
      const float cw = m[12] * x + m[13] * y + m[14] * z + m[15];
      const float cy = m[4] * x + m[5] * y + m[6] * z + m[7];
      if (!(std::fabs(cy) <= cw)) continue;
      const float inv = 1.f / cw;
      const int py = int(std::floor((cy * inv + 1.f) * 0.5f * float(height) + corner));
      const int y0 = std::max(py, 0), y1 = std::min(py + size, height);
      bool mine = false;
      for (int row = y0; row < y1; ++row) mine |= owner[row] == thread;
      if (!mine) continue;
      const float cx = m[0] * x + m[1] * y + m[2] * z + m[3];
      const float cz = m[8] * x + m[9] * y + m[10] * z + m[11];
      // GL clips a point whose centre leaves the view volume (NaN fails too).
      if (!(std::fabs(cx) <= cw && std::fabs(cz) <= cw)) continue;
      const int px = int(std::floor((cx * inv + 1.f) * 0.5f * float(width) + corner));
      const int x0 = std::max(px, 0), x1 = std::min(px + size, width);
      if (x0 >= x1) continue;
      const uint64_t key = uint64_t(floatBits(cz * inv * 0.5f + 0.5f)) << 32 | (rgba ? rgba[i] : uniformRgba);
      for (int row = y0; row < y1; ++row) {
        if (owner[row] != thread) continue;
        uint64_t* line = pixels + size_t(row) * size_t(width);
        for (int col = x0; col < x1; ++col) line[col] = std::min(line[col], key);
        uint8_t* tileRow = tiles + size_t(row / kTileRows) * across;  // the band is this thread's
        for (int tx = x0 / kTileColumns; tx <= (x1 - 1) / kTileColumns; ++tx) tileRow[tx] = 1;
        box = {std::min(box.x0, x0), std::min(box.y0, row), std::max(box.x1, x1), std::max(box.y1, row + 1)};
      }
    }
    boxes[thread] = box;
  });
  mergeBoxes(boxes, threads);
}

size_t PointSplatter::prepare(int width, int height) {
  pixels_ = emptyPixels(size_t(width) * size_t(height));
  width_ = width, height_ = height;
  const size_t threads = std::clamp<size_t>(detail::cores(), 1, kMaxThreads);
  tilesAcross_ = (width + kTileColumns - 1) / kTileColumns;
  tiles_.assign(size_t(tilesAcross_) * size_t((height + kTileRows - 1) / kTileRows), 0);
  rowOwner_.resize(size_t(height));
  for (int row = 0; row < height; ++row) rowOwner_[size_t(row)] = uint8_t(bandOf(row, threads));
  return threads;
}

void PointSplatter::mergeBoxes(const std::array<Rect, kMaxThreads>& boxes, size_t threads) {
  Rect all{width_, height_, 0, 0};
  for (size_t t = 0; t < threads; ++t)
    if (!boxes[t].empty())
      all = {std::min(all.x0, boxes[t].x0), std::min(all.y0, boxes[t].y0), std::max(all.x1, boxes[t].x1),
             std::max(all.y1, boxes[t].y1)};
  if (!all.empty()) covered_ = all;
}

// The colour for each of kShadeSteps values of n.z (0..1, the normal's cosine
// to the headlight), premultiplied as MeshShading says: the per-pixel
// shading is one lookup (the specular power and byte rounding per pixel were
// a fifth of the triangle loop). Steps of 1/4095 change a channel by under
// one level at the views' specular power.
const std::vector<uint32_t>& PointSplatter::shadingTable(const MeshShading& shading) {
  const auto toByte = [](float c) { return uint32_t(std::clamp(c, 0.f, 1.f) * 255.f + 0.5f); };
  const uint32_t alpha = toByte(shading.opacity) << 24;
  shades_.resize(kShadeSteps);
  for (size_t i = 0; i < kShadeSteps; ++i) {
    const float df = float(i) / float(kShadeSteps - 1);
    const float sf = df > 0.f ? std::pow(df, shading.specularPower) : 0.f;
    uint32_t rgba = alpha;
    for (int k = 0; k < 3; ++k)
      rgba |= toByte(shading.ambient[k] + df * shading.diffuse[k] + sf * shading.specular[k]) << (8 * k);
    shades_[i] = rgba;
  }
  return shades_;
}

void PointSplatter::splatTriangles(const float* xyz, const float* normals, size_t vertexCount,
                                   const uint32_t* triangles, size_t triangleCount, const double worldToClip[16],
                                   const double worldToView[16], const MeshShading& shading, int width,
                                   int height) {
  covered_ = {};
  if (width <= 0 || height <= 0 || vertexCount == 0 || triangleCount == 0) return;
  const size_t threads = prepare(width, height);
  float m[16], v[16];
  for (int k = 0; k < 16; ++k) m[k] = float(worldToClip[k]), v[k] = float(worldToView[k]);
  // Vertices once: window position and depth (NaN behind the camera or
  // outside the depth range: their triangles are dropped) and the view
  // normal, together in 32 bytes (half a cache line) a vertex.
  screen_.resize(kVertexFloats * vertexCount);
  parallelFor(threads, [&](size_t thread) {
    for (size_t i = vertexCount * thread / threads, end = vertexCount * (thread + 1) / threads; i < end; ++i) {
      const float x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
      const float cw = m[12] * x + m[13] * y + m[14] * z + m[15];
      const float cz = m[8] * x + m[9] * y + m[10] * z + m[11];
      float* s = &screen_[kVertexFloats * i];
      if (!(cw > 0 && std::fabs(cz) <= cw)) {
        s[0] = s[1] = s[2] = std::numeric_limits<float>::quiet_NaN();
      } else {
        const float inv = 1.f / cw;
        s[0] = ((m[0] * x + m[1] * y + m[2] * z + m[3]) * inv + 1.f) * 0.5f * float(width);
        s[1] = ((m[4] * x + m[5] * y + m[6] * z + m[7]) * inv + 1.f) * 0.5f * float(height);
        s[2] = cz * inv * 0.5f + 0.5f;
      }
      const float nx = normals[3 * i], ny = normals[3 * i + 1], nz = normals[3 * i + 2];
      for (int r = 0; r < 3; ++r) s[4 + r] = v[4 * r] * nx + v[4 * r + 1] * ny + v[4 * r + 2] * nz;
    }
  });
  const std::vector<uint32_t>& shades = shadingTable(shading);
  const float shadeScale = float(kShadeSteps - 1);
  std::array<Rect, kMaxThreads> boxes;
  uint64_t* pixels = pixels_;
  const uint8_t* owner = rowOwner_.data();
  uint8_t* tiles = tiles_.data();
  const size_t across = size_t(tilesAcross_);
  const float* sc = screen_.data();
  // Which threads' rows each triangle touches (bit per thread; 0: culled,
  // degenerate or dropped), found once for all: most triangles are a pixel
  // or two high, within one band.
  triangleOwners_.resize(triangleCount);
  uint16_t* owners = triangleOwners_.data();
  parallelFor(threads, [&](size_t thread) {
    for (size_t t = triangleCount * thread / threads, end = triangleCount * (thread + 1) / threads; t < end; ++t) {
      const uint32_t* tri = &triangles[3 * t];
      const float* a = &sc[kVertexFloats * tri[0]];
      const float* b = &sc[kVertexFloats * tri[1]];
      const float* c = &sc[kVertexFloats * tri[2]];
      owners[t] = 0;
      const float area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if (!(area != 0.f)) continue;  // degenerate, or a vertex dropped (NaN)
      const bool back = area < 0.f;  // clockwise on the screen (y up): the back side
      if ((back && shading.cullBack) || (!back && shading.cullFront)) continue;
      const int y0 = std::max(int(std::ceil(std::min({a[1], b[1], c[1]}) - 0.5f)), 0);
      const int y1 = std::min(int(std::floor(std::max({a[1], b[1], c[1]}) - 0.5f)), height - 1);
      uint16_t mask = 0;
      for (int row = y0; row <= y1 && mask != (1u << threads) - 1; ++row) mask |= uint16_t(1u << owner[row]);
      owners[t] = mask;
    }
  });
  parallelFor(threads, [&](size_t thread) {
    Rect box{width, height, 0, 0};
    const uint16_t mine = uint16_t(1u << thread);
    for (size_t t = 0; t < triangleCount; ++t) {
      if (!(owners[t] & mine)) continue;
      const uint32_t* tri = &triangles[3 * t];
      const float* a = &sc[kVertexFloats * tri[0]];
      const float* b = &sc[kVertexFloats * tri[1]];
      const float* c = &sc[kVertexFloats * tri[2]];
      const float top = std::max({a[1], b[1], c[1]}), bottom = std::min({a[1], b[1], c[1]});
      const int y0 = std::max(int(std::ceil(bottom - 0.5f)), 0);
      const int y1 = std::min(int(std::floor(top - 0.5f)), height - 1);
      const float area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      const bool back = area < 0.f;
      const int x0 = std::max(int(std::ceil(std::min({a[0], b[0], c[0]}) - 0.5f)), 0);
      const int x1 = std::min(int(std::floor(std::max({a[0], b[0], c[0]}) - 0.5f)), width - 1);
      if (x0 > x1 || y0 > y1) continue;
      const float inv = 1.f / area;
      const float flip = back ? -1.f : 1.f;
      bool wrote = false;
      for (int row = y0; row <= y1; ++row) {
        if (owner[row] != thread) continue;
        const float py = float(row) + 0.5f;
        uint64_t* line = pixels + size_t(row) * size_t(width);
        uint8_t* tileRow = tiles + size_t(row / kTileRows) * across;  // the band is this thread's
        for (int col = x0; col <= x1; ++col) {
          const float px = float(col) + 0.5f;
          // Barycentric weights of a, b, c (edge functions over the area).
          const float wa = ((b[0] - px) * (c[1] - py) - (b[1] - py) * (c[0] - px)) * inv;
          const float wb = ((c[0] - px) * (a[1] - py) - (c[1] - py) * (a[0] - px)) * inv;
          const float wc = 1.f - wa - wb;
          if (wa < 0.f || wb < 0.f || wc < 0.f) continue;
          const float depth = wa * a[2] + wb * b[2] + wc * c[2];
          const uint64_t depthKey = uint64_t(floatBits(depth)) << 32;
          if (depthKey >= (line[col] & 0xffffffff00000000ull)) continue;
          float n[3];
          for (int r = 0; r < 3; ++r) n[r] = wa * a[4 + r] + wb * b[4 + r] + wc * c[4 + r];
          const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
          const float df = length > 0.f ? std::min(std::max(0.f, flip * n[2] / length), 1.f) : 0.f;
          line[col] = depthKey | shades[size_t(df * shadeScale + 0.5f)];
          tileRow[col / kTileColumns] = 1;
          wrote = true;
        }
      }
      // The triangle's box (its untouched pixels stay empty: depth 1).
      if (wrote) box = {std::min(box.x0, x0), std::min(box.y0, y0), std::max(box.x1, x1 + 1), std::max(box.y1, y1 + 1)};
    }
    boxes[thread] = box;
  });
  mergeBoxes(boxes, threads);
}

void PointSplatter::takeCovered(std::vector<uint32_t>& rgba, std::vector<float>& depth) {
  const Rect r = covered_;
  rgba.resize(size_t(r.width()) * size_t(r.height()));
  depth.resize(rgba.size());
  parallelFor(size_t(r.height()), [&](size_t row) {
    const uint64_t* in = pixels_ + (size_t(r.y0) + row) * size_t(width_) + size_t(r.x0);
    uint32_t* colourOut = &rgba[row * size_t(r.width())];
    float* depthOut = &depth[row * size_t(r.width())];
    for (int x = 0; x < r.width(); ++x) {
      colourOut[x] = uint32_t(in[x]);
      depthOut[x] = in[x] == kEmpty ? 1.f : keyDepth(in[x]);
    }
  });
  clearCovered();
}

// Only the written tiles hold keys: emptying them leaves the buffer empty.
void PointSplatter::clearCovered() {
  const size_t across = size_t(tilesAcross_);
  const size_t bands = across ? tiles_.size() / across : 0;
  parallelFor(bands, [&](size_t band) {
    forEachRun(&tiles_[band * across], across, [&](size_t first, size_t end) {
      const size_t x0 = first * kTileColumns, x1 = std::min(end * kTileColumns, size_t(width_));
      for (size_t y = band * kTileRows, last = std::min(y + kTileRows, size_t(height_)); y < last; ++y)
        std::fill(pixels_ + y * size_t(width_) + x0, pixels_ + y * size_t(width_) + x1, kEmpty);
    });
  });
  std::fill(tiles_.begin(), tiles_.end(), 0);
  covered_ = {};
  releaseLargePixels();
}

vtkStandardNewMacro(PointSplatMapper);

PointSplatMapper::PointSplatMapper() = default;

PointSplatMapper::~PointSplatMapper() = default;

void PointSplatMapper::ComputeBounds() {
  vtkPolyData* poly = this->GetInput();
  if (!poly || !poly->GetPoints() || poly->GetNumberOfPoints() == 0) return Superclass::ComputeBounds();
  poly->GetPoints()->GetBounds(this->Bounds);
}

void PointSplatMapper::ReleaseGraphicsResources(vtkWindow* window) {
  drawer_.release(window);
  Superclass::ReleaseGraphicsResources(window);
}

void currentViewport(vtkRenderer* renderer, int viewport[4]) {
  static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow())->GetState()->vtkglGetIntegerv(GL_VIEWPORT,
                                                                                                  viewport);
}

void cameraMatrices(vtkRenderer* renderer, vtkActor* actor, double worldToClip[16], double worldToView[16]) {
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* clip = camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  if (actor->GetIsIdentity()) {
    vtkMatrix4x4::DeepCopy(worldToClip, clip);
    vtkMatrix4x4::DeepCopy(worldToView, view);
    return;
  }
  vtkMatrix4x4::Multiply4x4(clip->GetData(), actor->GetMatrix()->GetData(), worldToClip);
  vtkMatrix4x4::Multiply4x4(view->GetData(), actor->GetMatrix()->GetData(), worldToView);
}

// RGBA per point from the mapper's scalars (part colours, a lookup table), or
// null and `uniform` set to the actor's colour when the scalars are off.
const uint32_t* PointSplatMapper::pointColours(vtkActor* actor, uint32_t& uniform) {
  vtkProperty* property = actor->GetProperty();
  uniform = packRgba(property->GetColor(), property->GetOpacity());
  vtkUnsignedCharArray* mapped = this->MapScalars(this->GetInput(), property->GetOpacity());
  if (!mapped || mapped->GetNumberOfComponents() != 4 ||
      mapped->GetNumberOfTuples() != this->GetInput()->GetNumberOfPoints())
    return nullptr;
  if (mapped->GetMTime() != coloursTime_ || colours_.size() != size_t(mapped->GetNumberOfTuples())) {
    colours_.resize(size_t(mapped->GetNumberOfTuples()));
    std::memcpy(colours_.data(), mapped->GetPointer(0), colours_.size() * sizeof(uint32_t));
    coloursTime_ = mapped->GetMTime();
  }
  return colours_.data();
}

void PointSplatMapper::RenderPiece(vtkRenderer* renderer, vtkActor* actor) {
  vtkPolyData* poly = this->GetInput();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  auto* points = poly && poly->GetPoints() ? vtkFloatArray::SafeDownCast(poly->GetPoints()->GetData()) : nullptr;
  // Picking renders ids, not colours: VTK's own points do that.
  drewOnCpu_ = !renderer->GetSelector() && window && points && drawer_.usable();
  if (!drewOnCpu_) return Superclass::RenderPiece(renderer, actor);
  int viewport[4];
  currentViewport(renderer, viewport);
  double worldToClip[16], worldToView[16];
  cameraMatrices(renderer, actor, worldToClip, worldToView);
  uint32_t uniform = 0;
  const uint32_t* colours = pointColours(actor, uniform);
  const int pointSize = int(std::lround(actor->GetProperty()->GetPointSize()));
  splatter_.splat(points->GetPointer(0), size_t(points->GetNumberOfTuples()), colours, uniform, worldToClip,
                  viewport[2], viewport[3], pointSize);
  const bool shaded = eyeDomeLightingOn(renderer);
  const EyeDome eyeDome = shaded ? eyeDomeFor(renderer, pointSize) : EyeDome{};
  if (drawer_.draw(renderer, splatter_, viewport, shaded ? &eyeDome : nullptr)) return;
  drewOnCpu_ = false;
  Superclass::RenderPiece(renderer, actor);
}

SplatDrawer::SplatDrawer() = default;

SplatDrawer::~SplatDrawer() = default;

void SplatDrawer::release(vtkWindow* window) {
  if (vertexArray_) vertexArray_->ReleaseGraphicsResources();
  if (vertexBuffer_) vertexBuffer_->ReleaseGraphicsResources();
  vertexArray_ = nullptr;
  vertexBuffer_ = nullptr;
  if (keyTexture_) keyTexture_->ReleaseGraphicsResources(window);
  keyTexture_ = nullptr;
  textureSize_ = {0, 0};
}

namespace {

// A viewport-sized texture of two 32-bit unsigned integers a texel: a key.
vtkSmartPointer<vtkTextureObject> newKeyTexture(vtkOpenGLRenderWindow* window, const int viewport[4]) {
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetInternalFormat(GL_RG32UI);
  texture->SetFormat(GL_RG_INTEGER);
  texture->SetDataType(GL_UNSIGNED_INT);
  texture->Allocate2D(unsigned(viewport[2]), unsigned(viewport[3]), 2, VTK_UNSIGNED_INT);
  return texture;
}

}  // namespace

bool SplatDrawer::draw(vtkRenderer* renderer, PointSplatter& splatter, const int viewport[4],
                       const EyeDome* eyeDome) {
  const PointSplatter::Rect r = splatter.covered();
  if (r.empty()) return true;
  // However this ends, the splatter's buffer is left empty for the next frame.
  struct Cleared {
    PointSplatter& splatter;
    ~Cleared() { splatter.clearCovered(); }
  } cleared{splatter};
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  const size_t stride = size_t(splatter.width());
  uint64_t* first = splatter.keys() + size_t(r.y0) * stride + size_t(r.x0);
  if (eyeDome) shadeEyeDome(first, stride, r.width(), r.height(), *eyeDome, distances_);
  if (!keyTexture_ || textureSize_[0] != viewport[2] || textureSize_[1] != viewport[3]) {
    if (keyTexture_) keyTexture_->ReleaseGraphicsResources(window);
    keyTexture_ = newKeyTexture(window, viewport);
    textureSize_ = {viewport[2], viewport[3]};
  }
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(kVertexShader, kFragmentShader, "");
  if (!program || !program->GetCompiled()) {
    vtkGenericWarningMacro("render: the point splat shaders did not compile; VTK's GL draws the clouds and meshes");
    failed_ = true;
    return false;
  }
  tileTriangles(splatter, viewport[2], viewport[3], vertices_);
  if (vertices_.empty()) return true;
  // The covered rectangle straight from the splatter's rows: no copy of ours.
  keyTexture_->Activate();
  glPixelStorei(GL_UNPACK_ROW_LENGTH, GLint(stride));
  glTexSubImage2D(GL_TEXTURE_2D, 0, r.x0, r.y0, r.width(), r.height(), GL_RG_INTEGER, GL_UNSIGNED_INT, first);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  program->SetUniformi("keys", keyTexture_->GetTextureUnit());
  const float size[2] = {float(viewport[2]), float(viewport[3])};
  program->SetUniform2f("viewportSize", size);
  if (!vertexArray_) {
    vertexArray_ = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    vertexBuffer_ = vtkSmartPointer<vtkOpenGLBufferObject>::New();
  }
  vertexArray_->Bind();
  vertexBuffer_->Upload(vertices_, vtkOpenGLBufferObject::ArrayBuffer);
  vertexArray_->AddAttributeArray(program, vertexBuffer_, "pixelIn", 0, 2 * sizeof(float), VTK_FLOAT, 2, false);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices_.size() / 2));
  vertexArray_->Release();
  keyTexture_->Deactivate();
  return true;
}

}  // namespace sf::render
