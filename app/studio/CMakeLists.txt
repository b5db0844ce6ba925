# shapefactor-studio: the Qt6 main window. The widgets live in a static library
# so the GUI tests (tests/gui/) drive exactly the code the executable runs.
if(NOT SF_BUILD_GUI)
  return()
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Concurrent)

file(GLOB STUDIO_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
list(REMOVE_ITEM STUDIO_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")

add_library(sf_studio STATIC ${STUDIO_SOURCES} "${PROJECT_SOURCE_DIR}/resources/studio.qrc")
set_target_properties(sf_studio PROPERTIES AUTORCC ON)
target_include_directories(sf_studio PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sf_studio PUBLIC
  Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts Qt6::Concurrent
  sf::pipeline sf::project sf::report sf::io sf::mesh sf::render sf::shapefactor sf::grading ${VTK_LIBRARIES})
sf_set_warnings(sf_studio)

add_executable(shapefactor-studio main.cpp)
target_link_libraries(shapefactor-studio PRIVATE sf_studio)
target_compile_definitions(shapefactor-studio PRIVATE SF_VERSION="${PROJECT_VERSION}")
sf_set_warnings(shapefactor-studio)
vtk_module_autoinit(TARGETS sf_studio shapefactor-studio MODULES ${VTK_LIBRARIES})
add_dependencies(apps shapefactor-studio)
install(TARGETS shapefactor-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
