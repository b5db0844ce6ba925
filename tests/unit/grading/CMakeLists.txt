sf_add_test(test_grading
  SOURCES TestDelimitedText.cpp TestSizeChart.cpp TestSurfaceCheck.cpp TestGrader.cpp TestGradeRun.cpp TestSizeRun.cpp
          GradingTestModel.cpp
  DEPS sf::grading sf::shapefactor sf::io sf_test_support LABELS unit)
# The test model is made from one population scan through the real step plugins.
add_dependencies(test_grading sf_step_load sf_step_clean sf_step_align sf_step_landmarks sf_step_segment sf_step_slice
  sf_step_resample sf_step_mesh sf_step_measure)
