sf_add_module(measure
  SOURCES ConvexHull.cpp BodySections.cpp MeshSections.cpp CloudSections.cpp
          FoldFinder.cpp BodyMeasurer.cpp Measure.cpp AxisSections.cpp
          PlateauSearch.cpp BodyVolume.cpp MeshMeasurer.cpp
  PUBLIC_DEPS sf::core)
