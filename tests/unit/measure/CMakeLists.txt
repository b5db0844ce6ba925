sf_add_test(test_measure
  SOURCES TestConvexHull.cpp TestMeshSections.cpp TestFoldFinder.cpp TestMeasure.cpp TestBodyMeasurer.cpp
          TestMeshMeasurer.cpp TestGivenLandmarks.cpp
          SyntheticBodies.cpp
  DEPS sf::measure sf::phantom LABELS unit)

find_package(nlohmann_json 3.11 REQUIRED)
sf_add_test(test_measure_truth
  SOURCES TestMeasureGroundTruth.cpp GroundTruthBody.cpp
  DEPS sf::measure nlohmann_json::nlohmann_json LABELS integration TIMEOUT 600)
