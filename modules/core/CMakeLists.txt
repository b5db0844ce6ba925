sf_add_module(core
  SOURCES Error.cpp
  PUBLIC_DEPS Eigen3::Eigen)
