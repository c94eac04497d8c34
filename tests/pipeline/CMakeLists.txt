lsm_add_test(test_pipeline
  SOURCES
    test_FrameRange.cpp
    test_StageTimer.cpp
    test_RawlogSource.cpp
    test_lsm_build_app.cpp
    test_lsm_build_errors.cpp
    test_lsm_build_methods.cpp
    test_lsm_build_motion.cpp
  DEPS lsm::all nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc
  # ctest names are the GoogleTest names (FrameRange.*, LsmBuildApp.*, ...): run them with ctest -L pipeline
  PROPERTIES LABELS pipeline)
target_include_directories(test_pipeline PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/common)
# End-to-end tests run the built binaries (lsm-sim makes the rawlog, lsm-build is under test);
# their paths come from compile definitions. The simulated rawlog is cached in the build tree,
# keyed by the scene, config/sim.ini and the files below (lsm-sim and the libraries it runs).
target_compile_definitions(test_pipeline PRIVATE
  LSM_BUILD_BIN="$<TARGET_FILE:lsm-build>"
  LSM_SIM_BIN="$<TARGET_FILE:lsm-sim>"
  LSM_SIM_STAMP_FILES="$<TARGET_FILE:lsm-sim>|$<TARGET_FILE:lsm_sim>|$<TARGET_FILE:lsm_core>"
  LSM_PIPELINE_SIM_CACHE="${CMAKE_CURRENT_BINARY_DIR}/sim_cache")
add_dependencies(test_pipeline lsm-build lsm-sim)
