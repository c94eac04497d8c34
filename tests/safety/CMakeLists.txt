lsm_add_test(test_safety SOURCES test_SafetyAnalyzer.cpp test_EvidenceColumns.cpp test_ProjectionRules.cpp test_MotionFusion.cpp DEPS lsm::all)
