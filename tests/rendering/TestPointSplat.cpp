// The cloud's CPU point splatter (render/PointSplatMapper.h) against what it
// replaces: VTK's GL points give the same picture, and other actors (the
// landmark spheres) are hidden behind the points or drawn over them by depth.
#include "RenderFixture.h"
#include "render/Camera.h"
#include "render/CloudView.h"
#include "render/ColorMap.h"
#include "render/ImageCompare.h"
#include "render/MorphView.h"
#include "render/MovingMeshMapper.h"
#include "render/PointSplatMapper.h"
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

namespace {

using namespace sf;
using namespace sf::render;

FigureOptions figureOptions() {
  FigureOptions options;
  options.width = test::kBaselineWidth;
  options.height = test::kBaselineHeight;
  return options;
}

void writeIfAsked(const RgbaImage& image, const char* name) {
  if (const char* dir = std::getenv("SF_RENDER_OUT")) writePng(image, std::string(dir) + "/" + name);
}

// Hands the actor's drawing back to VTK's own GL mapper (same input, colours, property).
void drawWithVtksGlMapper(vtkActor* actor) {
  auto gl = vtkSmartPointer<vtkPolyDataMapper>::New();
  gl->ShallowCopy(actor->GetMapper());
  actor->SetMapper(gl);
}

// Whether a cloud or mesh mapper of the renderer drew its last frame on the CPU.
bool drewOnCpu(vtkRenderer* renderer) {
  vtkActorCollection* actors = renderer->GetActors();
  actors->InitTraversal();
  while (vtkActor* a = actors->GetNextActor()) {
    if (auto* points = PointSplatMapper::SafeDownCast(a->GetMapper()); points && points->drewOnCpu()) return true;
    if (auto* mesh = MovingMeshMapper::SafeDownCast(a->GetMapper()); mesh && mesh->drewOnCpu()) return true;
  }
  return false;
}

// The scene drawn by the CPU (scene(false)) against VTK's GL (scene(true))
// from the front, side and iso: the same silhouette, and at most `maxShare`
// of the pixels differing by more than `tolerance`.
void expectSameAsVtksGl(const std::function<SceneBuilder(bool)>& scene, int tolerance, double maxShare,
                        const std::string& name) {
  for (CameraPreset camera : {CameraPreset::Front, CameraPreset::Side, CameraPreset::Iso}) {
    FigureOptions options = figureOptions();
    options.camera = camera;
    // The CPU's image from a view kept open, to ask its mappers how they drew.
    OffscreenView view(options.width, options.height);
    scene(false)(view.renderer());
    applyCamera(view.renderer(), camera);
    const RgbaImage cpu = view.capture();
    EXPECT_TRUE(drewOnCpu(view.renderer())) << name << ": VTK's GL path drew it";
    const RgbaImage gl = renderFigure(scene(true), options);
    writeIfAsked(cpu, (name + "_cpu.png").c_str());
    writeIfAsked(gl, (name + "_gl.png").c_str());
    const double body = foregroundShare(gl, {255, 255, 255});
    EXPECT_GT(body, 0.05);
    EXPECT_NEAR(foregroundShare(cpu, {255, 255, 255}), body, 0.002);
    const ImageDifference d = compareImages(cpu, gl, tolerance);
    std::printf("%s, camera %d: %zu of %d pixels differ by more than %d\n", name.c_str(), int(camera),
                d.differingPixels, cpu.width * cpu.height, tolerance);
    EXPECT_LT(d.differingShare, maxShare) << name << ", camera " << int(camera);
  }
}

// The truth body's cloud by part, drawn by the splatter or, with glPoints,
// by VTK's own mapper of the same points and colours.
SceneBuilder partCloud(bool glPoints) {
  return [glPoints](vtkRenderer* r) {
    const test::TruthBody& b = test::truthBody();
    CloudViewOptions options;
    options.showLandmarks = false;
    vtkActor* cloud = addCloudView(r, {&b.points, &b.parts, nullptr, nullptr}, options);
    ASSERT_TRUE(PointSplatMapper::SafeDownCast(cloud->GetMapper()));
    if (glPoints) drawWithVtksGlMapper(cloud);
  };
}

// The Height and Distance colourings add a scalar bar before the points'
// actor: the view still returns the cloud's actor (it returned none).
TEST(PointSplat, CloudViewReturnsTheCloudsActorWhateverTheColouring) {
  const test::TruthBody& b = test::truthBody();
  const std::vector<float> distances(b.points.size(), 1.f);
  for (CloudColoring coloring : {CloudColoring::Part, CloudColoring::Height, CloudColoring::Distance}) {
    OffscreenView view(64, 64);
    CloudViewOptions options;
    options.coloring = coloring;
    vtkActor* cloud = addCloudView(view.renderer(), {&b.points, &b.parts, &distances, nullptr}, options);
    ASSERT_NE(cloud, nullptr) << "colouring " << int(coloring);
    EXPECT_TRUE(PointSplatMapper::SafeDownCast(cloud->GetMapper())) << "colouring " << int(coloring);
    EXPECT_EQ(cloud->GetMapper()->GetInput()->GetNumberOfPoints(), vtkIdType(b.points.size()));
  }
}

// Only pixels on the edge of a point may differ (rounding of its position).
TEST(PointSplat, CloudLooksAsWithVtksGlPointsFromEverySide) {
  expectSameAsVtksGl(partCloud, 32, 0.002, "cloud");
}

// An unlit sphere of pure colour at `centre` (mm, body frame).
void addSphere(vtkRenderer* r, const Vec3& centre, double radius, std::array<double, 3> rgb) {
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->SetCenter(centre.x(), centre.y(), centre.z());
  sphere->SetRadius(radius);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetLighting(false);
  r->AddActor(actor);
}

TEST(PointSplat, SpheresInsideTheBodyAreHiddenAndInFrontAreDrawn) {
  const test::TruthBody& b = test::truthBody();
  Vec3 torso = Vec3::Zero();
  float front = 0;  // the body faces -Y: its nearest point to a front camera
  size_t count = 0;
  for (size_t i = 0; i < b.points.size(); ++i) {
    front = std::min(front, b.points[i].y());
    if (b.parts[i] != uint8_t(Part::Torso)) continue;
    torso += b.points[i];
    ++count;
  }
  ASSERT_GT(count, 1000u);
  torso /= float(count);
  const RgbaImage image = renderFigure([&](vtkRenderer* r) {
    partCloud(false)(r);
    addSphere(r, torso, 40, {1, 0, 1});                                     // inside: hidden
    addSphere(r, Vec3(torso.x(), front - 150, torso.z() - 200), 40, {0, 1, 0});  // in front: seen
  }, figureOptions());
  writeIfAsked(image, "splat_spheres.png");
  // Both spheres have the same size on screen (about 700 pixels here); the
  // hidden one may show only through the odd gap between points.
  const size_t hidden = countPixelsNear(image, {255, 0, 255}, 10);
  const size_t seen = countPixelsNear(image, {0, 255, 0}, 10);
  std::printf("sphere pixels: inside the torso %zu, in front %zu\n", hidden, seen);
  EXPECT_GT(seen, 400u) << "the sphere in front of the body is hidden";
  EXPECT_LT(hidden, seen / 40) << "the sphere inside the torso shows through";
}

// The CPU half alone: every pixel a point covers holds the nearest point's
// colour and depth, and the buffer is empty again for the next frame.
TEST(PointSplat, SplatterKeepsTheNearestPointPerPixel) {
  // Identity projection: clip = world, so x, y in -1..1 span the viewport.
  const double identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const float xyz[] = {0.f, 0.f, 0.5f,    // far, red
                       0.f, 0.f, -0.5f,   // near, green: wins
                       0.9f, 0.9f, 0.f,   // alone, top right
                       3.f, 0.f, 0.f};    // outside the view: dropped
  const uint32_t rgba[] = {0xff0000ffu, 0xff00ff00u, 0xffff0000u, 0xffffffffu};
  PointSplatter splatter;
  for (int frame = 0; frame < 2; ++frame) {
    splatter.splat(xyz, 4, rgba, 0, identity, 10, 10, 2);
    const PointSplatter::Rect r = splatter.covered();
    // Centres at pixel 5 (x = 0) and 9.5 (x = 0.9): 2x2 squares 4..5 and 9 (clipped at the edge).
    EXPECT_EQ(r.x0, 4);
    EXPECT_EQ(r.y0, 4);
    EXPECT_EQ(r.x1, 10);
    EXPECT_EQ(r.y1, 10);
    std::vector<uint32_t> colours;
    std::vector<float> depth;
    splatter.takeCovered(colours, depth);
    const auto at = [&](int x, int y) { return size_t(y - r.y0) * size_t(r.width()) + size_t(x - r.x0); };
    for (int y = 4; y <= 5; ++y)
      for (int x = 4; x <= 5; ++x) {
        EXPECT_EQ(colours[at(x, y)], 0xff00ff00u);
        EXPECT_FLOAT_EQ(depth[at(x, y)], 0.25f);  // window depth of z = -0.5
      }
    EXPECT_EQ(colours[at(9, 9)], 0xffff0000u);
    EXPECT_FLOAT_EQ(depth[at(7, 7)], 1.f);  // no point there
  }
}

}  // namespace

namespace {

// The cloud view built into one offscreen renderer with a CloudViewCache, as
// the Studio's cloud tab rebuilds it, against a fresh build of the same inputs.
struct CachedCloud {
  OffscreenView view{test::kBaselineWidth, test::kBaselineHeight};
  CloudViewCache cache;
  vtkActor* build(const CloudViewInput& input, bool cached) {
    removeViewPropsKeepingResources(view.renderer());
    vtkActor* cloud = addCloudView(view.renderer(), input, {}, cached ? &cache : nullptr);
    applyCamera(view.renderer(), CameraPreset::Front);
    return cloud;
  }
};

TEST(CloudViewCache, RebuildPutsBackWhatIsUnchangedAndShowsWhatChanged) {
  const test::TruthBody& b = test::truthBody();
  Landmarks landmarks = b.landmarks;
  std::vector<uint8_t> parts = b.parts;
  CachedCloud cached, fresh;
  vtkActor* first = cached.build({&b.points, &parts, nullptr, &landmarks}, true);
  const RgbaImage before = cached.view.capture();

  // A drag's preview: one landmark moves, the cloud is put back as it was.
  landmarks.at(0).position += Vec3(0.f, 0.f, 150.f);
  EXPECT_EQ(cached.build({&b.points, &parts, nullptr, &landmarks}, true), first);
  fresh.build({&b.points, &parts, nullptr, &landmarks}, false);
  const RgbaImage moved = cached.view.capture();
  EXPECT_GT(compareImages(moved, before).differingPixels, 50u) << "the moved landmark does not show";
  EXPECT_LT(compareImages(moved, fresh.view.capture()).differingShare, 0.0005);

  // A rerun that relabels the points: the same cloud actor, in the new colours.
  for (uint8_t& p : parts)
    if (p == uint8_t(Part::Torso)) p = uint8_t(Part::Head);
  EXPECT_EQ(cached.build({&b.points, &parts, nullptr, &landmarks}, true), first);
  fresh.build({&b.points, &parts, nullptr, &landmarks}, false);
  const RgbaImage relabelled = cached.view.capture();
  writeIfAsked(relabelled, "cache_relabelled.png");
  const std::array<uint8_t, 3> torso = {uint8_t(partColors()[int(Part::Torso)][0] * 255 + 0.5),
                                        uint8_t(partColors()[int(Part::Torso)][1] * 255 + 0.5),
                                        uint8_t(partColors()[int(Part::Torso)][2] * 255 + 0.5)};
  EXPECT_GT(countPixelsNear(before, torso, 6), 1000u);
  EXPECT_LT(countPixelsNear(relabelled, torso, 6), 20u) << "the old part colours are still drawn";
  EXPECT_LT(compareImages(relabelled, fresh.view.capture()).differingShare, 0.0005);
}

}  // namespace

namespace {

// The truth body's mesh in the morph view, drawn by MovingMeshMapper's CPU
// path or, with glMesh, by VTK's own mapper of the same mesh and property.
SceneBuilder morphMesh(bool glMesh) {
  return [glMesh](vtkRenderer* r) {
    const test::TruthBody& b = test::truthBody();
    MorphViewInput input;
    input.vertices = &b.meshVertices;
    input.faces = &b.meshFaces;
    vtkActor* mesh = addMorphView(r, input);
    if (glMesh) drawWithVtksGlMapper(mesh);
  };
}

// Shading within a few levels (8 of 255) but for pixels on the silhouette
// and on triangle edges.
TEST(MeshSplat, MorphMeshLooksAsWithVtksGlTrianglesFromEverySide) {
  expectSameAsVtksGl(morphMesh, 8, 0.003, "morph");
}

}  // namespace
