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
# The level study (not a test: writes profiles for scripts/level-study.py).
add_executable(study_levels StudyLevels.cpp)
target_link_libraries(study_levels PRIVATE sf_test_support sf::phantom sf::measure GTest::gtest)
target_compile_definitions(study_levels PRIVATE SF_SHARED_DATA_DIR="${SF_SHARED_DATA_DIR}"
  SF_BINARY_DIR="${CMAKE_BINARY_DIR}")
sf_set_warnings(study_levels)
add_dependencies(study_levels sf_step_load sf_step_clean sf_step_align sf_step_landmarks
  sf_step_segment sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
