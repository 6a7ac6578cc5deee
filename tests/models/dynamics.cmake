# Tests of models/dynamics: leme_test(NAME model sources...)
