sf_add_module(landmarks
  SOURCES FrontalSilhouette.cpp ApexRefinement.cpp LandmarkDetector.cpp
  PUBLIC_DEPS sf::core opencv_core
  PRIVATE_DEPS opencv_imgproc)
target_include_directories(sf_landmarks SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
