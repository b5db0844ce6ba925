sf_add_test(test_shapefactor
  SOURCES TestFitAccumulator.cpp TestFitShard.cpp TestModelFile.cpp TestSizeCalibration.cpp SyntheticPopulation.cpp
  DEPS sf::shapefactor sf::mesh sf::io LABELS unit)
