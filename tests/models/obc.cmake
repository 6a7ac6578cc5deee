# Tests of models/obc: leme_test(NAME model sources...)
