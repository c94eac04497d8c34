lsm_add_test(test_import
  SOURCES
    test_calibration_files.cpp
    test_lsm_import.cpp
  DEPS lsm::all lsm::importer opencv_imgcodecs
  PROPERTIES LABELS import)
target_include_directories(test_import PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(test_import PRIVATE LSM_IMPORT_BIN="$<TARGET_FILE:lsm-import>")
add_dependencies(test_import lsm-import)
