# Tests of models/illumination: leme_test(NAME model sources...)
