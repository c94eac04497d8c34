lsm_add_test(test_eval
  SOURCES
    test_CellMetrics.cpp
    test_CellEvaluation.cpp
    test_CellReport.cpp
    test_lsm_eval_app.cpp
    test_DisparityEvaluation.cpp
    test_SafetyFigure.cpp
  DEPS lsm::all nlohmann_json::nlohmann_json opencv_imgcodecs)
target_include_directories(test_eval PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# End-to-end tests run the built binary; its path comes from a compile definition.
target_compile_definitions(test_eval PRIVATE LSM_EVAL_BIN="$<TARGET_FILE:lsm-eval>")
add_dependencies(test_eval lsm-eval)
