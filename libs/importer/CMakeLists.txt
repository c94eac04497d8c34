lsm_add_library(importer
  SOURCES
    src/StereoCalibrationFiles.cpp
    src/PoseFiles.cpp
    src/ImportApp.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::core mrpt::obs mrpt::img mrpt::config
  PRIVATE_DEPS mrpt::containers opencv_core opencv_imgcodecs)
