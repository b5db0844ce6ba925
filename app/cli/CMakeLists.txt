# The `shapefactor` command. A subcommand is one Command<Name>.cpp file plus one
# line in CommandTable.cpp.
add_executable(shapefactor
  main.cpp
  ArgumentList.h ArgumentList.cpp
  Command.h CommandContext.cpp
  CommandTable.h CommandTable.cpp
  CommandHelp.cpp
  CommandPlugins.cpp
  CommandProcess.cpp ScanBatch.h ScanBatch.cpp
  CommandDemo.cpp CommandMeasure.cpp
  CommandFit.cpp CommandMorph.cpp CommandEvaluate.cpp BodyMeshFile.h BodyMeshFile.cpp
  CommandGrade.cpp)
target_link_libraries(shapefactor PRIVATE sf::shapefactor sf::grading)
set_target_properties(shapefactor PROPERTIES OUTPUT_NAME shapefactor AUTOMOC OFF)
target_link_libraries(shapefactor PRIVATE sf::pipeline sf::report sf::phantom sf::io sf::measure Qt6::Core)
target_compile_definitions(shapefactor PRIVATE SF_VERSION="${PROJECT_VERSION}")
sf_set_warnings(shapefactor)
# Figures: `render` is always listed; its VTK half is a library of its own,
# opened by that command only (CommandRender.cpp), so no other command loads
# VTK or the GUI libraries at start-up. It resolves the command framework
# (ArgumentList, CommandContext) from the executable, hence ENABLE_EXPORTS.
target_sources(shapefactor PRIVATE CommandRender.cpp)
if(TARGET sf_render)
  set(SF_RENDER_LIBRARY_DIR "${CMAKE_INSTALL_LIBDIR}/shapefactor")
  set_target_properties(shapefactor PROPERTIES ENABLE_EXPORTS ON)
  add_library(sf_cli_render MODULE RenderFigure.cpp RenderInputs.h RenderInputs.cpp)
  target_link_libraries(sf_cli_render PRIVATE shapefactor sf::render sf::mesh sf::io sf::pipeline Qt6::Core)
  set_target_properties(sf_cli_render PROPERTIES AUTOMOC OFF PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${SF_RENDER_LIBRARY_DIR}" INSTALL_RPATH "$ORIGIN/..")
  sf_set_warnings(sf_cli_render)
  vtk_module_autoinit(TARGETS sf_cli_render MODULES ${VTK_LIBRARIES})
  target_compile_definitions(shapefactor PRIVATE
    SF_RENDER_LIBRARY="../${SF_RENDER_LIBRARY_DIR}/sf_cli_render.so")
  add_dependencies(apps sf_cli_render)
  install(TARGETS sf_cli_render LIBRARY DESTINATION ${SF_RENDER_LIBRARY_DIR})
endif()
add_dependencies(apps shapefactor)
install(TARGETS shapefactor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
