lsm_add_library(motion
  SOURCES
    src/GroundProjection.cpp
    src/HistogramMode.cpp
    src/MotionDropOffDetector.cpp
    src/MotionDropOffDetector_params.cpp
    src/MotionEdges.cpp
    src/MotionDense.cpp
    src/MotionFeatures.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::core lsm::stereo mrpt::poses mrpt::config opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_features2d opencv_ximgproc opencv_video)
