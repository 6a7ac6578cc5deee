# Tests of models/environment: leme_test(NAME model sources...)
