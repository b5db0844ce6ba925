sf_add_test(test_landmarks SOURCES TestLandmarkDetector.cpp DEPS sf::landmarks sf::phantom LABELS unit)
