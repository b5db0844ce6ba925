# Image-baseline tests (F3D style, label `rendering`): run under Xvfb, e.g.
# xvfb-run -a -s "-screen 0 1920x1080x24" ctest -L rendering. Baselines are
# made by scripts/update-baselines.sh.
sf_add_test(test_render_image_tools SOURCES TestImageTools.cpp
  DEPS sf::render LABELS rendering)
vtk_module_autoinit(TARGETS test_render_image_tools MODULES ${VTK_LIBRARIES})
sf_add_test(test_render_scene_data SOURCES TestSceneData.cpp DEPS sf::render LABELS rendering)
vtk_module_autoinit(TARGETS test_render_scene_data MODULES ${VTK_LIBRARIES})
sf_add_test(test_render_command SOURCES TestRenderCommand.cpp
  DEPS sf::render sf::io sf_test_support Qt6::Core LABELS rendering)
add_dependencies(test_render_command shapefactor sf_cli_render)

if(NOT EXISTS "${SF_SHARED_DATA_DIR}/population/f001.scan.ply")
  message(WARNING "No population scans at ${SF_SHARED_DATA_DIR}: view baseline tests not built")
  return()
endif()
sf_add_test(test_render_views SOURCES TestRenderViews.cpp TestSizeRunViews.cpp TestPointSplat.cpp TestEyeDome.cpp RenderFixture.h RenderFixture.cpp
  DEPS sf::render sf::mesh sf::pipeline sf_test_support LABELS rendering TIMEOUT 600)
vtk_module_autoinit(TARGETS test_render_views MODULES ${VTK_LIBRARIES})
# The views are of a body made by the real step plugins of this build.
add_dependencies(test_render_views sf_step_load sf_step_clean sf_step_align sf_step_landmarks sf_step_segment
  sf_step_slice sf_step_resample sf_step_mesh sf_step_measure)
