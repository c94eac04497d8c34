lsm_add_test(test_pose
  SOURCES
    test_TrajectoryError.cpp
    test_ScanGeometry.cpp
    test_PoseParameters.cpp
    test_PoseEstimatorModes.cpp
    test_PoseOnSena.cpp
    test_PoseOnSimulation.cpp
  DEPS lsm::all lsm::pose lsm::core mrpt::slam)
target_include_directories(test_pose PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
# The simulation tests generate their rawlogs with lsm-sim at test time.
target_compile_definitions(test_pose PRIVATE LSM_SIM_BIN="$<TARGET_FILE:lsm-sim>")
add_dependencies(test_pose lsm-sim)
