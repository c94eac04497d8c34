lsm_add_test(test_motion
  SOURCES test_GroundProjection.cpp test_HistogramMode.cpp test_MotionDropOffDetector.cpp
  DEPS lsm::all opencv_imgproc opencv_imgcodecs)
target_include_directories(test_motion PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/common)
