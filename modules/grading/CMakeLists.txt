# Grading: a size chart or customer table -> one morphed, re-measured body per
# row (`shapefactor grade`).
sf_add_module(grading
  SOURCES DelimitedText.cpp ColumnMap.cpp SizeChart.cpp SurfaceCheck.cpp Grader.cpp GradeTable.cpp
          GradeJournal.cpp GradeSummary.cpp GradeRun.cpp SizeRun.cpp
  PUBLIC_DEPS sf::shapefactor sf::core
  PRIVATE_DEPS sf::io Qt6::Core)
