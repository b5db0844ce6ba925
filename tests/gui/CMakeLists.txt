# GUI tests (QTest helpers inside GoogleTest) under Xvfb: the README test
# command runs ctest inside xvfb-run. Label: gui.
if(NOT TARGET sf_studio)
  return()
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
file(GLOB GUI_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
sf_add_test(sf_gui_tests SOURCES ${GUI_TEST_SOURCES} DEPS sf_studio sf::phantom Qt6::Test
            LABELS gui TIMEOUT 600)
vtk_module_autoinit(TARGETS sf_gui_tests MODULES ${VTK_LIBRARIES})
