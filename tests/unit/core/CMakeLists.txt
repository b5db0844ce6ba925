sf_add_test(test_core SOURCES TestError.cpp TestBodyFrame.cpp TestParallelFor.cpp TestLowestValues.cpp DEPS sf::core LABELS unit)
