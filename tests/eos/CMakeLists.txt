foisph_test(test_eos SOURCES test_eos.cpp LIBS foisph_eos)
