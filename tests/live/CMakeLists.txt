lsm_add_test(test_live
  SOURCES
    test_live_replay.cpp
    test_rawlog_edit.cpp
  DEPS lsm::all lsm::live lsm::importer nlohmann_json::nlohmann_json opencv_imgcodecs
  PROPERTIES LABELS live)
target_include_directories(test_live PRIVATE ${PROJECT_SOURCE_DIR}/tests/common ${PROJECT_SOURCE_DIR}/tests/pipeline)
# The simulated rawlog is the one tests/pipeline makes (same cache folder, same key).
target_compile_definitions(test_live PRIVATE
  LSM_BUILD_BIN="$<TARGET_FILE:lsm-build>"
  LSM_SIM_BIN="$<TARGET_FILE:lsm-sim>"
  LSM_LIVE_BIN="$<TARGET_FILE:lsm-live>"
  LSM_SIM_STAMP_FILES="$<TARGET_FILE:lsm-sim>|$<TARGET_FILE:lsm_sim>|$<TARGET_FILE:lsm_core>"
  LSM_PIPELINE_SIM_CACHE="${PROJECT_BINARY_DIR}/tests/pipeline/sim_cache")
add_dependencies(test_live lsm-build lsm-sim lsm-live lsm-import)
