// Hand-placed landmarks (MeasureOptions::givenLandmarks, for the Studio's
// drag): measureMesh uses them instead of the ones it finds, and the sizes
// that rest on a landmark follow it. On the phantom (an A-pose body).
#include "core/Error.h"
#include "measure/Measure.h"
#include "phantom/PhantomBody.h"
#include <gtest/gtest.h>

namespace {

const sf::PhantomBody& phantom() {
  static const sf::PhantomBody body{sf::PhantomSizes{}};
  return body;
}

sf::Measurements measure(const sf::MeasureOptions& options = {}) {
  const sf::PhantomMesh& mesh = phantom().mesh();
  return sf::measureMesh(mesh.vertices, mesh.faces, mesh.part, &phantom().landmarks(), options);
}

const sf::Measurements& found() {
  static const sf::Measurements m = measure();
  return m;
}

double size(const sf::Measurements& m, const char* name) { return m.values.at(name); }

}  // namespace

// Dropping every landmark where measureMesh found it changes no size.
TEST(GivenLandmarks, EveryLandmarkGivenWhereItWasFoundKeepsEverySize) {
  sf::MeasureOptions options;
  for (const std::string& name : sf::givenLandmarkNames()) {
    ASSERT_TRUE(found().points.count(name)) << name;
    options.givenLandmarks[name] = found().points.at(name);
  }
  const sf::Measurements again = measure(options);
  for (const auto& [name, value] : found().values) EXPECT_NEAR(again.values.at(name), value, 0.01) << name;
  for (const std::string& name : sf::givenLandmarkNames())
    EXPECT_EQ(again.points.at(name), found().points.at(name)) << name;
}

// The left acromion 20 mm further out along the acromion chord: the tape over
// the back ends 20 mm further out, so it grows by at most 20 mm (a straight
// piece replaces a piece of the same path) and by at least 20 x cos(60 deg)
// (the tape leaves the acromion towards the back at less than 60 degrees to
// the chord on a shoulder's top); 20 mm inwards it shrinks, by at most 20 mm.
// The arm length is the mean of the two straight acromion-wrist distances
// (shorter when the acromion moves out towards the abducted arm's wrist).
TEST(GivenLandmarks, MovingAnAcromionOutwardsWidensTheShouldersAndMovesTheArmLength) {
  const sf::Vec3 left = found().points.at("left_acromion"), right = found().points.at("right_acromion");
  const sf::Vec3 outwards = (left - right).normalized();
  for (const double move : {20.0, -20.0}) {
    sf::MeasureOptions options;
    const sf::Vec3 moved = left + float(move) * outwards;
    options.givenLandmarks["left_acromion"] = moved;
    const sf::Measurements m = measure(options);
    const double change = size(m, "shoulder_width") - size(found(), "shoulder_width");
    EXPECT_LE(std::abs(change), 20.0 + 1e-6) << move;
    EXPECT_GT(change * move, 0) << move;
    if (move > 0) {
      EXPECT_GE(change, 10.0);
    }
    EXPECT_EQ(m.points.at("left_acromion"), moved);
    EXPECT_EQ(m.points.at("right_acromion"), right);  // the other one is still found
    const double armLength = 0.5 * ((moved - m.points.at("left_wrist")).norm() +
                                    (right - m.points.at("right_wrist")).norm());
    EXPECT_NEAR(size(m, "arm_length"), armLength, 1e-4) << move;
    EXPECT_NE(size(m, "arm_length"), size(found(), "arm_length")) << move;
  }
}

// A knee placed 10 mm higher on one leg: knee_height (the mean of both legs'
// knee levels) rises by 5 mm, and the knee girth is taken at the new level.
TEST(GivenLandmarks, AKneePlacedHigherRaisesTheKneeHeight) {
  sf::MeasureOptions options;
  options.givenLandmarks["left_knee"] = found().points.at("left_knee") + sf::Vec3(0, 0, 10);
  const sf::Measurements m = measure(options);
  EXPECT_NEAR(size(m, "knee_height") - size(found(), "knee_height"), 5.0, 0.01);
  EXPECT_NE(size(m, "knee"), size(found(), "knee"));
}

// The navel placed by hand sets waist_navel's level.
TEST(GivenLandmarks, TheNavelSetsTheWaistAtTheNavel) {
  sf::MeasureOptions options;
  const sf::Vec3 navel = found().points.at("navel") + sf::Vec3(0, 0, 15);
  options.givenLandmarks["navel"] = navel;
  const sf::Measurements m = measure(options);
  EXPECT_NEAR(m.levels.at("waist_navel"), navel.z(), 1e-4);
  EXPECT_EQ(m.points.at("navel"), navel);
}

TEST(GivenLandmarks, AnUnknownNameIsABadUsageError) {
  sf::MeasureOptions options;
  options.givenLandmarks["left_elbow"] = sf::Vec3::Zero();
  try {
    measure(options);
    FAIL() << "no error";
  } catch (const sf::Error& e) {
    EXPECT_EQ(e.kind(), sf::ErrorKind::BadUsage);
    EXPECT_NE(std::string(e.what()).find("left_elbow"), std::string::npos);
  }
}
