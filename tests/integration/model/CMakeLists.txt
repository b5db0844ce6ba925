find_package(nlohmann_json 3.11 REQUIRED)
sf_add_test(test_model_population SOURCES TestModelPopulation.cpp
  DEPS sf::shapefactor nlohmann_json::nlohmann_json LABELS integration TIMEOUT 1800)  # ASan: about 10 min on 2 busy cores
# The bodies are made by the real `shapefactor process` with the step plugins.
add_dependencies(test_model_population shapefactor sf_step_load sf_step_clean sf_step_align sf_step_landmarks
  sf_step_segment sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
