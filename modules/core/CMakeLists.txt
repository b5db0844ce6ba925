sf_add_module(core
  SOURCES Error.cpp HeapReuse.cpp ParallelFor.cpp
  PUBLIC_DEPS Eigen3::Eigen)
