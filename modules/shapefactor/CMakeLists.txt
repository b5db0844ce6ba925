sf_add_module(shapefactor
  SOURCES BodyFile.cpp FitAccumulator.cpp Model.cpp ModelFile.cpp Morpher.cpp PopulationBody.cpp LeaveOneOut.cpp
          SizeCalibration.cpp
          SurfaceDistance.cpp
  PUBLIC_DEPS sf::core sf::measure sf::bodyfile
  PRIVATE_DEPS sf::io sf::mesh Qt6::Core)
