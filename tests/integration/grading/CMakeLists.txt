# `shapefactor grade` on ANSUR II rows with a model fitted on the processed public scans.
if(EXISTS "${SF_SHARED_DATA_DIR}/ansur/ANSUR_II_FEMALE.csv")
  sf_add_test(test_grade_ansur SOURCES TestGradeAnsur.cpp
    DEPS sf_test_support sf::io Qt6::Core LABELS integration TIMEOUT 900)
  target_compile_definitions(test_grade_ansur PRIVATE SF_CLI_PATH="$<TARGET_FILE:shapefactor>")
  add_dependencies(test_grade_ansur shapefactor sf_step_load sf_step_clean sf_step_align sf_step_landmarks
    sf_step_segment sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
endif()
