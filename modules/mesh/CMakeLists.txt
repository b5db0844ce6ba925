sf_add_module(mesh
  SOURCES BuildMesh.cpp MeshDistance.cpp
  PUBLIC_DEPS sf::core)
