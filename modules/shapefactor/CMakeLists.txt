sf_add_module(shapefactor
  SOURCES FitAccumulator.cpp Model.cpp ModelFile.cpp Morpher.cpp PopulationBody.cpp LeaveOneOut.cpp
          SizeCalibration.cpp BodyFile.cpp
          SurfaceDistance.cpp
  PUBLIC_DEPS sf::core sf::measure
  PRIVATE_DEPS sf::io sf::mesh Qt6::Core)
