sf_add_module(bodyfile SOURCES BodyFile.cpp BodyFileMeta.cpp
  PUBLIC_DEPS sf::core PRIVATE_DEPS sf::io sf::mesh Qt6::Core)
