sf_add_plugin(sf_step_segment SOURCES SegmentPlugin.h SegmentStep.cpp DEPS sf::segment)
