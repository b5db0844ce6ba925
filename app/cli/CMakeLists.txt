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
# Figures: `render` is always listed; with the render module (SF_BUILD_GUI) it works.
target_sources(shapefactor PRIVATE CommandRender.cpp)
if(TARGET sf_render)
  target_sources(shapefactor PRIVATE RenderInputs.h RenderInputs.cpp)
  target_link_libraries(shapefactor PRIVATE sf::render sf::mesh sf::io)
endif()
add_dependencies(apps shapefactor)
install(TARGETS shapefactor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
