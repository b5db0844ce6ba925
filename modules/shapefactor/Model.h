#pragma once
// A fitted shape-factor model (METHOD.md steps 7-8 and "beyond the paper"):
// the reference body v_ref at sizes g_ref and, per point (mesh vertices, then
// the landmarks as extra points), a 3 x m factor matrix R so that a new body is
//   v = v_ref + R (g - g_ref).
// Paper mode: column k of R is the one-size least-squares slope dv/dg_k.
// Joint mode: R is the multivariate least-squares (optionally ridge) fit of
// v = a + R g over all m sizes at once, so correlated sizes are not counted twice.
// Everything is in the body frame, mm.
#include "core/BodyMesh.h"
#include "core/Landmarks.h"
#include "shapefactor/PopulationBody.h"
#include "shapefactor/SizeCalibration.h"
#include <map>
#include <string>
#include <vector>

namespace sf::shapefactor {

enum class FitMode { Paper, Joint };
const char* fitModeName(FitMode mode);
FitMode parseFitMode(const std::string& text);  // "paper" | "joint", else BadUsage

// The population's sizes (in the model's size order), for ranges, warnings and
// the size regression that predicts unset sizes.
struct PopulationSizes {
  int count = 0;
  std::vector<double> mean, min, max;
  std::vector<double> covariance;  // m x m, row-major, divided by n
};

// Everything a model is made of; Model checks its consistency.
struct ModelData {
  FitMode mode = FitMode::Joint;
  std::vector<std::string> sizes;      // m size names
  std::vector<double> gRef;            // m reference sizes, mm
  std::string reference = "mean";      // "mean" or the member's name
  double ridge = 0.0;                  // mm^2, added to the size covariance's diagonal
  // kg/L of body_mass_kg: the density the bodies were measured with, so the
  // model's morphs weigh what its bodies weighed.
  double density = MeasureOptions{}.density;
  // mm its morphs' bust girth gets back for the rings' rounding, as its bodies'
  // did (MeasureOptions::bustRingDeficit); 0 in models fit before it travelled,
  // whose sizes were taken without it.
  double bustRingDeficit = kBustRingDeficitMm;
  PopulationSizes population;
  std::vector<std::string> members;    // names of the fitted bodies
  BodyMesh layout;                     // faces, part, rings; vertices = reference body
  std::vector<Vec3> referencePoints;   // vertices, kLandmarkCount landmarks, kLevelCount level markers
  std::vector<float> factors;          // per point [axis x,y,z][size k]: 3 m floats
  std::vector<float> r2PerSize;        // per point, m: share of variance size k alone explains
  std::vector<float> r2Fit;            // per point: R^2 of the model's own prediction
  std::vector<float> residualRms;      // per point: RMS distance of bodies to the prediction, mm
  // Joint mode with size calibration: J (m x m, row-major) = d(measured size of
  // the morph)/d(model input) of the raw least-squares factors; the stored
  // factors are the raw ones times J^-1. Empty: not calibrated.
  std::vector<double> sizeJacobian;
  SizeCalibration calibration;         // the rest of the measured-size map (empty: none)
};

struct MorphedBody {
  std::vector<Vec3> vertices;  // body frame, mm, the model's mesh layout
  Landmarks landmarks;         // morphed like the vertices
  GirthLevels levels{};        // the morph's bust, underbust, waist, hip levels (kLevelNames)
};

class Model {
public:
  // Throws sf::Error(BadInput) if the arrays do not fit together.
  explicit Model(ModelData data);

  const ModelData& data() const { return data_; }
  FitMode mode() const { return data_.mode; }
  const std::vector<std::string>& sizes() const { return data_.sizes; }
  int sizeIndex(const std::string& name) const;  // -1 if the model has no such size
  size_t vertexCount() const { return data_.layout.vertices.size(); }
  const BodyMesh& referenceMesh() const { return data_.layout; }
  Landmarks referenceLandmarks() const;

  // Full size vector: the given sizes, the others at g_ref. Unknown names: BadUsage.
  std::vector<double> sizeVector(const std::map<std::string, double>& sizes) const;
  // The unset sizes predicted from the set ones by the population's linear size
  // regression (conditional mean under the population covariance).
  std::vector<double> predictedSizeVector(const std::map<std::string, double>& sizes) const;

  // The model inputs whose morph measures `sizes` (a full size vector), from
  // the calibration; `sizes` itself for an uncalibrated model.
  std::vector<double> inputsFor(const std::vector<double>& sizes) const;

  // The body for the given sizes (unset ones at g_ref), through inputsFor.
  // About 1 ms for 140k vertices.
  MorphedBody morph(const std::map<std::string, double>& sizes) const;
  // The body for model inputs (no calibration applied); allocation-free for
  // live sliders: `body` is reused between calls.
  void morphInto(const std::vector<double>& sizeVector, MorphedBody& body) const;

  // Per-vertex fields for heatmaps (mesh vertices only, not the landmarks).
  Vec3 factor(size_t vertex, int size) const;
  std::vector<float> factorMagnitude(const std::string& size) const;   // |r_k|, mm per mm
  std::vector<float> factorAlongNormal(const std::string& size) const; // r_k . n (outward +)
  std::vector<float> r2(const std::string& size) const;                // one-size R^2
  std::vector<float> r2Fit() const;                                    // the model's R^2
  std::vector<float> residualRms() const;                              // mm
  const std::vector<Vec3>& referenceNormals() const { return normals_; }

private:
  int requireSize(const std::string& name) const;
  void computeNormals();

  ModelData data_;
  std::vector<Vec3> normals_;
};

}  // namespace sf::shapefactor
