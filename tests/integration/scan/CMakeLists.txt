sf_add_test(test_scan_steps SOURCES TestFrameLandmarksParts.cpp
  DEPS sf_test_support sf::align sf::landmarks sf::segment LABELS integration TIMEOUT 600)
