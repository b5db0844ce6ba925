sf_add_test(test_phantom
  SOURCES TestConvexHullGirth.cpp TestPhantomBody.cpp TestPhantomScan.cpp
          TestPopulationSampler.cpp
  DEPS sf::phantom LABELS unit)
