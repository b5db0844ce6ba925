sf_add_test(test_mesh SOURCES TestBuildMesh.cpp TestMeshDistance.cpp DEPS sf::mesh LABELS unit)
sf_add_test(test_rings_phantom SOURCES TestRingsPhantom.cpp
  DEPS sf::slice sf::resample sf::mesh sf::phantom LABELS unit)
if(EXISTS "${SF_SHARED_DATA_DIR}/population")
  find_package(nlohmann_json 3.11 REQUIRED)
  sf_add_test(test_rings_population SOURCES TestRingsPopulation.cpp
    DEPS sf::slice sf::resample sf::mesh nlohmann_json::nlohmann_json
    LABELS integration TIMEOUT 600)
endif()
