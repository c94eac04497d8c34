lsm_add_test(test_stereo
  SOURCES
    test_DisparityToPoints.cpp
    test_GroundCalibration.cpp
    test_StereoParameters.cpp
    test_CorrelationStereo.cpp
    test_StereoRectifier.cpp
    test_Middlebury.cpp
    test_PlaneModels.cpp
    test_AlphaExpansion.cpp
    test_GraphSegmenter.cpp
    test_SegmentationStereo.cpp
    test_MiddleburySS.cpp
  DEPS lsm::all lsm::stereo opencv_imgcodecs opencv_imgproc)
target_include_directories(test_stereo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# SS tests reach the private steps of SegmentationStereo (libs/stereo/src/SegmentationStereoSteps.h).
target_include_directories(test_stereo PRIVATE ${PROJECT_SOURCE_DIR}/libs/stereo/src)
