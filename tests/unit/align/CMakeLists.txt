sf_add_test(test_align SOURCES TestAlign.cpp DEPS sf::align sf::phantom LABELS unit)
