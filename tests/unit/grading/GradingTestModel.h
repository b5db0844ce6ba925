#pragma once
// A small, predictable model for the grading tests, on a real body (one
// population scan through the step plugins): sizes bust and stature; bust
// moves every torso vertex away from its ring's centre by 1/(2 pi) mm per mm
// (a circle's girth grows by exactly the request), stature stretches every point
// vertically from the floor. Population range: bust +-60 mm, stature +-80 mm.
#include "shapefactor/Model.h"
#include <memory>

namespace sf::grading::test {

struct TestModel {
  std::shared_ptr<const shapefactor::Model> model;
  double bust = 0, stature = 0;  // g_ref
};

// Built once per process; nullptr model if the population data is missing.
const TestModel& gradingTestModel();

}  // namespace sf::grading::test
