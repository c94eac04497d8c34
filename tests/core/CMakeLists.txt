lsm_add_test(test_core
  SOURCES
    test_LabelsGrid.cpp
    test_SafetyMapFiles.cpp
    test_Trajectory.cpp
    test_Params.cpp
    test_RawlogWriter.cpp
    test_FileUtils.cpp
    test_Allocator.cpp
  DEPS lsm::all opencv_imgcodecs)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
