lsm_add_test(test_stereo
  SOURCES
    test_DisparityToPoints.cpp
    test_StereoParameters.cpp
    test_CorrelationStereo.cpp
    test_StereoRectifier.cpp
    test_Middlebury.cpp
  DEPS lsm::all lsm::stereo opencv_imgcodecs opencv_imgproc)
target_include_directories(test_stereo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
