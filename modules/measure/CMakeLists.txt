sf_add_module(measure
  SOURCES ConvexHull.cpp BodySections.cpp MeshSections.cpp CloudSections.cpp
          FoldFinder.cpp BodyMeasurer.cpp Measure.cpp
  PUBLIC_DEPS sf::core)
