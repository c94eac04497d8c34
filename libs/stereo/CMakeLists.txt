lsm_add_library(stereo
  SOURCES
    src/DisparityAlgorithm.cpp
    src/CorrelationStereo.cpp
    src/CorrelationStereo_params.cpp
    src/DisparityFilters.cpp
    src/StereoRectifier.cpp
    src/DisparityToPoints.cpp
    src/GroundCalibration.cpp
    src/GraphSegmenter.cpp
    src/PlaneModels.cpp
    src/AlphaExpansion.cpp
    src/SegmentationStereo.cpp
    src/SegmentationStereo_params.cpp
    src/SegmentationStereo_planes.cpp
    src/SegmentationStereo_refine.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::core mrpt::obs mrpt::poses mrpt::config opencv_core
  PRIVATE_DEPS mrpt::vision mrpt::img opencv_imgproc opencv_calib3d opencv_ximgproc lsm::maxflow Threads::Threads)
