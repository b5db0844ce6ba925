sf_add_module(segment SOURCES Segmenter.cpp ArmGaps.cpp
  PUBLIC_DEPS sf::core PRIVATE_DEPS sf::landmarks opencv_imgproc)
