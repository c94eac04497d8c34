lsm_add_test(test_pose
  SOURCES
    test_TrajectoryError.cpp
  DEPS lsm::all lsm::pose lsm::core)
target_include_directories(test_pose PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(test_pose PRIVATE LSM_SIM_BIN="$<TARGET_FILE:lsm-sim>")
