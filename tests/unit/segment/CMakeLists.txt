sf_add_test(test_segment SOURCES TestSegmenter.cpp DEPS sf::segment sf::landmarks sf::phantom LABELS unit)
