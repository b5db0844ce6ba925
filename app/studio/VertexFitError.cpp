#include "VertexFitError.h"

#include "mesh/MeshDistance.h"

namespace sf::studio {

std::vector<float> vertexFitError(const BodyState& state, int stride) {
  if (!state.mesh || state.mesh->faces.empty() || state.bodyPoints.empty()) return {};
  const BodyMesh& mesh = *state.mesh;
  const MeshDistance distance(mesh.vertices, mesh.faces);
  std::vector<double> sum(mesh.vertices.size(), 0.0);
  std::vector<int> count(mesh.vertices.size(), 0);
  for (size_t i = 0; i < state.bodyPoints.size(); i += size_t(std::max(stride, 1))) {
    const Vec3& p = state.bodyPoints[i];
    const int vertex = distance.nearestVertex(p);
    if (vertex < 0) continue;
    sum[size_t(vertex)] += distance.distance(p);
    ++count[size_t(vertex)];
  }
  std::vector<float> error(mesh.vertices.size(), 0.f);
  for (size_t v = 0; v < error.size(); ++v)
    error[v] = count[v] > 0 ? float(sum[v] / count[v]) : 0.f;
  return error;
}

}  // namespace sf::studio
