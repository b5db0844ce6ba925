// The data behind the interactive views, without rendering: the mesh normals
// that live morphing updates in place, and the cloud's two levels of detail.
#include "render/CloudView.h"
#include "render/MorphView.h"
#include "render/VtkData.h"

#include <vtkActor.h>
#include <vtkDataArray.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace sf;
using namespace sf::render;

namespace {

// An axis-aligned box of 8 vertices and 12 outward-wound triangles.
struct Box {
  std::vector<Vec3> vertices;
  std::vector<Triangle> faces;
};

Box unitBox(float scale) {
  Box b;
  for (int i = 0; i < 8; ++i)
    b.vertices.emplace_back(scale * float(i & 1), scale * float((i >> 1) & 1), scale * float((i >> 2) & 1));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    b.faces.push_back({q[0], q[1], q[2]});
    b.faces.push_back({q[0], q[2], q[3]});
  }
  return b;
}

vtkPolyData* meshOf(vtkActor* actor) { return vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput()); }

// Every vertex normal of the box points away from its centre.
void expectOutward(vtkPolyData* mesh, float scale) {
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i) {
    double p[3], n[3];
    mesh->GetPoint(i, p);
    normals->GetTuple(i, n);
    double dot = 0, length = 0;
    for (int k = 0; k < 3; ++k) dot += n[k] * (p[k] - scale / 2), length += n[k] * n[k];
    EXPECT_NEAR(length, 1.0, 1e-5);
    EXPECT_GT(dot, 0.0) << "vertex " << i;
  }
}

}  // namespace

TEST(SceneData, MeshNormalsPointOutwardsAndFollowMovedVertices) {
  vtkNew<vtkRenderer> renderer;
  Box box = unitBox(1.f);
  vtkActor* actor = addMorphView(renderer, {&box.vertices, &box.faces, {}, ""});
  expectOutward(meshOf(actor), 1.f);
  vtkDataArray* before = meshOf(actor)->GetPointData()->GetNormals();
  double corner[3];
  before->GetTuple(7, corner);  // vertex 7 = (1,1,1): along the diagonal
  EXPECT_NEAR(corner[2], 1 / std::sqrt(3.0), 1e-5);
  // Twice the size: still outward. Then flatten it to a thin slab: the top
  // and bottom faces dominate, so the corner normals turn to +-Z.
  Box moved = unitBox(2.f);
  updateMeshVertices(actor, moved.vertices);
  expectOutward(meshOf(actor), 2.f);
  for (Vec3& v : moved.vertices) v.z() *= 0.01f;
  updateMeshVertices(actor, moved.vertices);
  vtkDataArray* after = meshOf(actor)->GetPointData()->GetNormals();
  EXPECT_EQ(after, before) << "normals must be updated in place, not reallocated";
  after->GetTuple(7, corner);
  EXPECT_GT(corner[2], 0.95);
}

TEST(SceneData, CloudLevelsDrawEveryPointOnceWithLandmarksOnTheCoarseLevel) {
  std::vector<Vec3> points;
  std::vector<uint8_t> parts;
  for (int i = 0; i < 1000; ++i) {
    points.emplace_back(float(i), 0.f, float(i % 17));
    parts.push_back(uint8_t(i % kPartCount));
  }
  Landmarks landmarks;
  landmarks.valid = true;
  vtkNew<vtkRenderer> renderer;
  const CloudLevels levels = addCloudLevels(renderer, {&points, &parts, nullptr, &landmarks}, {}, 300);
  ASSERT_NE(levels.coarse, nullptr);
  ASSERT_NE(levels.detail, nullptr);
  vtkPolyData* coarse = meshOf(levels.coarse);
  vtkPolyData* detail = meshOf(levels.detail);
  EXPECT_EQ(coarse->GetNumberOfPoints(), 250);  // k = ceil(1000 / 300) = 4
  EXPECT_EQ(coarse->GetNumberOfPoints() + detail->GetNumberOfPoints(), 1000);
  std::set<double> xs;
  for (vtkPolyData* level : {coarse, detail})
    for (vtkIdType i = 0; i < level->GetNumberOfPoints(); ++i) xs.insert(level->GetPoint(i)[0]);
  EXPECT_EQ(xs.size(), 1000u) << "a point is missing or drawn twice";
  // Two point actors plus the landmark spheres, which belong to the coarse level only.
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 2 + 3);
}

TEST(SceneData, SmallCloudsHaveNoDetailLevel) {
  std::vector<Vec3> points(100, Vec3(1, 2, 3));
  CloudViewOptions options;
  options.coloring = CloudColoring::Height;
  vtkNew<vtkRenderer> renderer;
  const CloudLevels levels = addCloudLevels(renderer, {&points, nullptr, nullptr, nullptr}, options, 300);
  EXPECT_NE(levels.coarse, nullptr);
  EXPECT_EQ(levels.detail, nullptr);
}
