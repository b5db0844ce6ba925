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

TEST(SceneData, CloudViewDrawsEveryPointInOneActorWithTheLandmarks) {
  std::vector<Vec3> points;
  std::vector<uint8_t> parts;
  for (int i = 0; i < 1000; ++i) {
    points.emplace_back(float(i), 0.f, float(i % 17));
    parts.push_back(uint8_t(i % kPartCount));
  }
  Landmarks landmarks;
  landmarks.valid = true;
  vtkNew<vtkRenderer> renderer;
  vtkActor* cloud = addCloudView(renderer, {&points, &parts, nullptr, &landmarks});
  ASSERT_NE(cloud, nullptr);
  EXPECT_EQ(meshOf(cloud)->GetNumberOfPoints(), 1000);
  EXPECT_EQ(meshOf(cloud)->GetNumberOfVerts(), 1000);
  EXPECT_EQ(renderer->GetActors()->GetNumberOfItems(), 1 + 3);  // the points and three spheres
}
