# Interactive speed of the render module's views (run under Xvfb).
if(NOT TARGET sf_render OR NOT TARGET sf_shapefactor)
  return()
endif()
sf_add_benchmark(bench_render SOURCES BenchRender.cpp DEPS sf::render sf::io sf::shapefactor)
if(TARGET bench_render)
  vtk_module_autoinit(TARGETS bench_render MODULES ${VTK_LIBRARIES})
endif()
