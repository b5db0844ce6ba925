# VTK scene building and offscreen figure export; no Qt (the studio and the
# CLI both use it). Built only with SF_BUILD_GUI (VTK found).
if(NOT SF_BUILD_GUI)
  return()
endif()
find_package(X11 REQUIRED)  # libx11-dev comes with libvtk9-dev
sf_add_module(render
  SOURCES
    Camera.cpp CloudView.cpp ColorMap.cpp ContoursView.cpp EyeDomeLighting.cpp FigureExport.cpp HeatmapView.cpp
    ImageCompare.cpp MeshNormals.cpp MorphView.cpp MovingMeshMapper.cpp PointSplatMapper.cpp RgbaImage.cpp SizeRunViews.cpp
    ViewKind.cpp VtkData.cpp WindowSettings.cpp
  PUBLIC_DEPS sf::core ${VTK_LIBRARIES}
  PRIVATE_DEPS sf::io X11::X11)
# Lets always-built code (the CLI's render command) know the module is there.
target_compile_definitions(sf_render INTERFACE SF_HAVE_RENDER=1)
vtk_module_autoinit(TARGETS sf_render MODULES ${VTK_LIBRARIES})
