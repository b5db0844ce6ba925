sf_add_test(test_scan_steps SOURCES TestFrameLandmarksParts.cpp
  DEPS sf_test_support sf::align sf::landmarks sf::segment LABELS integration TIMEOUT 600)
sf_add_test(test_scan_pipeline SOURCES TestBodyMeshes.cpp
  DEPS sf_test_support sf::mesh sf::align sf::measure LABELS integration TIMEOUT 900)
# The pipeline test loads the real step plugins from the build tree.
add_dependencies(test_scan_pipeline sf_step_load sf_step_clean sf_step_align sf_step_landmarks sf_step_segment
  sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
sf_add_test(test_scan_cleaning SOURCES TestCleaning.cpp
  DEPS sf_test_support sf::phantom sf::report sf::shapefactor LABELS integration TIMEOUT 900)
add_dependencies(test_scan_cleaning sf_step_load sf_step_clean sf_step_align sf_step_landmarks
  sf_step_segment sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
sf_add_test(test_scan_stances SOURCES TestStances.cpp
  DEPS sf_test_support sf::phantom sf::report LABELS integration TIMEOUT 900)
add_dependencies(test_scan_stances sf_step_load sf_step_clean sf_step_align sf_step_landmarks
  sf_step_segment sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
sf_add_test(test_scan_mesh SOURCES TestMeshScans.cpp
  DEPS sf_test_support sf::report LABELS integration TIMEOUT 600)
add_dependencies(test_scan_mesh sf_step_load sf_step_clean sf_step_align sf_step_landmarks
  sf_step_segment sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
