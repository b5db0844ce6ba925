sf_add_test(test_clean SOURCES TestScanCleaner.cpp TestPointGrid.cpp TestSurfaceDenoise.cpp DEPS sf::clean sf::phantom LABELS unit)
