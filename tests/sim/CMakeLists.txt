lsm_add_test(test_sim
  SOURCES
    test_ConvexSolid.cpp
    test_StereoRenderer.cpp
    test_SensorSimulators.cpp
    test_GroundTruthLabels.cpp
    test_GroundTruthViews.cpp
    test_lsm_sim_app.cpp
    test_lsm_sim_errors.cpp
    test_DisparityTruth.cpp
  DEPS lsm::all opencv_imgcodecs opencv_imgproc opencv_calib3d)
target_include_directories(test_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/common)
# End-to-end tests run the built binary; its path comes from a compile definition.
target_compile_definitions(test_sim PRIVATE LSM_SIM_BIN="$<TARGET_FILE:lsm-sim>")
add_dependencies(test_sim lsm-sim)
