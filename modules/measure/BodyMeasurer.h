#pragma once
// Applies the size definitions to any BodySections (mesh or cloud). Each
// definition is one method so that tests and tools can inspect the levels.
#include "core/Landmarks.h"
#include "core/Measurements.h"
#include "measure/BodySections.h"
#include "measure/FoldFinder.h"
#include "measure/Measure.h"
#include <functional>

namespace sf {

struct Level {
  double z = 0;      // height of the section, mm
  double girth = 0;  // convex-hull perimeter there, mm
};

class BodyMeasurer {
public:
  BodyMeasurer(const BodySections& body, const MeasureOptions& options);

  // All sizes; throws sf::Error(BadInput) when a level cannot be found.
  Measurements measure(const Landmarks* landmarks) const;

  // Crotch height: the landmark if valid, else the lowest torso point.
  double crotchHeight(const Landmarks* landmarks) const;
  // Most anterior torso point of the breast area (between chestLow and
  // chestHigh); searchLow, when given, receives the search's final low edge.
  Vec3 bustPoint(double chestLow, double chestHigh, double* searchLow = nullptr) const;
  // Height of the bust girth: the bust point's, or its place on the breasts'
  // front plateau between searchLow (bustPoint's) and chestHigh when
  // options.bustPlateau > 0.
  double bustLevel(const Vec3& bust, double searchLow, double chestHigh) const;
  // Front profile of the sagittal section x = bust.x, from the bust point down.
  // The front profiles below the bust point at x = bust.x and at its mirror
  // about x = midX (the other breast), sampled at the same heights.
  std::pair<std::vector<ProfileSample>, std::vector<ProfileSample>> frontProfiles(
      const Vec3& bust, double midX) const;
  // Where both breasts' profiles bend into the inframammary fold.
  double underbustLevel(const Vec3& bust, double midX) const;
  // Minimum girth between low and high.
  Level waist(double low, double high) const;
  // Most posterior trunk point between low and high.
  Vec3 buttockPoint(double low, double high) const;
  // Height of the hip girth: the buttock point's, or its place on the back's
  // plateau when options.buttockPlateau > 0.
  double hipLevel(double low, double high) const;
  // Maximum girth between low and high.
  Level maxGirth(double low, double high) const;
  // The navel: on the front midline (x = xPlane) at options.navelShare of the
  // way from the crotch to the armpits; options.givenLandmarks' if it has one.
  Vec3 navel(double crotchZ, double armpitZ, double xPlane) const;

private:
  // Coarse-to-fine 1D search of the extreme girth in [low, high].
  Level searchGirth(double low, double high, bool smallest) const;
  Level levelAt(double z) const { return {z, body_.girth(z)}; }
  double buttockPlateauLevel(double low, double high) const;
  // max over section(z)'s points of value, for z = low, low + step, ... high.
  std::vector<double> profile(double low, double high, const std::function<double(const Vec2&)>& value) const;

  const BodySections& body_;
  MeasureOptions options_;
};

}  // namespace sf
