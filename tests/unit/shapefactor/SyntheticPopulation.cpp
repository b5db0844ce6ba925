#include "SyntheticPopulation.h"
#include "mesh/BuildMesh.h"
#include "shapefactor/PopulationBody.h"

namespace sf::shapefactor::test {

SyntheticPopulation makePopulation(int bodies, double noiseMm, bool correlated, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  SyntheticPopulation pop;
  pop.layout.rays = 3;
  pop.layout.ringsPerPart.fill(2);
  int offset = 0;
  for (int p = 0; p < kPartCount; ++p) {
    pop.layout.partOffset[size_t(p)] = offset;
    offset += 2 * 3 + 2;
  }
  pop.layout.vertices.assign(size_t(offset), Vec3::Zero());
  pop.layout.faces = ringMeshFaces(pop.layout.ringsPerPart, pop.layout.rays);
  for (int i = 0; i < offset; ++i) pop.layout.part.push_back(uint8_t(i / 8));
  pop.sizes = correlated ? std::vector<std::string>{"bust", "underbust"}
                         : std::vector<std::string>{"bust", "waist", "hip"};
  const long m = long(pop.sizes.size());
  const size_t points = size_t(offset) + kExtraPointCount;
  for (size_t p = 0; p < points; ++p) {
    pop.intercept.emplace_back(100 * normal(random), 100 * normal(random), 1000 + 100 * normal(random));
    Eigen::MatrixXd r(3, m);
    for (long a = 0; a < 3; ++a)
      for (long k = 0; k < m; ++k) r(a, k) = (correlated && k == 1) ? 0.0 : 0.3 * normal(random);
    pop.factors.push_back(r);
  }
  for (int b = 0; b < bodies; ++b) {
    std::vector<double> g;
    g.push_back(900 + 60 * normal(random));
    if (correlated) g.push_back(g[0] + 2 * normal(random));
    else for (long k = 1; k < m; ++k) g.push_back(700 + 200 * double(k - 1) + 50 * normal(random));
    const Eigen::Map<const Eigen::VectorXd> gv(g.data(), m);
    std::vector<Vec3> body;
    for (size_t p = 0; p < points; ++p) {
      const Eigen::Vector3d noise(normal(random), normal(random), normal(random));
      body.push_back((pop.intercept[p] + pop.factors[p] * gv + noiseMm * noise).cast<float>());
    }
    pop.g.push_back(g);
    pop.points.push_back(body);
  }
  return pop;
}

FitAccumulator accumulate(const SyntheticPopulation& pop) {
  FitAccumulator sums(pop.sizes, pop.layout, "body0");
  for (size_t b = 0; b < pop.g.size(); ++b) sums.add("body" + std::to_string(b), pop.points[b], pop.g[b]);
  return sums;
}

FitOptions plainFit(FitMode mode) {
  FitOptions options;
  options.mode = mode;
  options.measureReference = false;
  options.calibrateSizes = false;
  return options;
}

}  // namespace sf::shapefactor::test
