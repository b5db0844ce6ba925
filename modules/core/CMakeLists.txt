sf_add_module(core
  SOURCES Error.cpp HeapReuse.cpp
  PUBLIC_DEPS Eigen3::Eigen)
