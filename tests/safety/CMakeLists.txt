lsm_add_test(test_safety SOURCES test_SafetyAnalyzer.cpp DEPS lsm::all)
