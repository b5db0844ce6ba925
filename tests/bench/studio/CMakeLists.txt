# bench_studio: the Studio's own interactive figures, run as a user meets them
# (under Xvfb): the real window, the real plugins, the real views.
if(NOT TARGET sf_studio)
  return()
endif()
sf_add_benchmark(bench_studio SOURCES BenchStudio.cpp DEPS sf_studio)
if(TARGET bench_studio)
  vtk_module_autoinit(TARGETS bench_studio MODULES ${VTK_LIBRARIES})
endif()
