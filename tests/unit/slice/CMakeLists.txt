sf_add_test(test_slice SOURCES TestSlice.cpp DEPS sf::slice LABELS unit)
