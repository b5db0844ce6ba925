sf_add_test(test_bodyfile SOURCES TestBodyFile.cpp ../io/IoTestSupport.cpp
  DEPS sf::bodyfile sf::io sf::mesh LABELS unit)
target_include_directories(test_bodyfile PRIVATE ../io)
