#include "VertexFitError.h"

#include "core/ParallelFor.h"
#include "mesh/MeshDistance.h"

namespace sf::studio {

std::vector<float> vertexFitError(const BodyState& state, int stride) {
  if (!state.mesh || state.mesh->faces.empty() || state.bodyPoints.empty()) return {};
  const BodyMesh& mesh = *state.mesh;
  const MeshDistance distance(mesh.vertices, mesh.faces);
  const size_t step = size_t(std::max(stride, 1));
  const size_t samples = (state.bodyPoints.size() + step - 1) / step;
  // The queries in parallel, the sums in order (the same field on any core count).
  std::vector<int> nearest(samples);
  std::vector<float> gap(samples);
  parallelFor(samples, [&](size_t k) {
    const Vec3& p = state.bodyPoints[k * step];
    nearest[k] = distance.nearestVertex(p);
    if (nearest[k] >= 0) gap[k] = distance.distance(p);
  });
  std::vector<double> sum(mesh.vertices.size(), 0.0);
  std::vector<int> count(mesh.vertices.size(), 0);
  for (size_t k = 0; k < samples; ++k) {
    if (nearest[k] < 0) continue;
    sum[size_t(nearest[k])] += gap[k];
    ++count[size_t(nearest[k])];
  }
  std::vector<float> error(mesh.vertices.size(), 0.f);
  for (size_t v = 0; v < error.size(); ++v)
    error[v] = count[v] > 0 ? float(sum[v] / count[v]) : 0.f;
  return error;
}

}  // namespace sf::studio
