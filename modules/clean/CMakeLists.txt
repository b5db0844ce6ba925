sf_add_module(clean
  SOURCES PointGrid.cpp FloorFinder.cpp NoiseEstimate.cpp SurfaceDenoise.cpp PoleFinder.cpp ScanCleaner.cpp
  PUBLIC_DEPS sf::core)
