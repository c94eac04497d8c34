lsm_add_library(core
  SOURCES
    src/Labels.cpp
    src/FileUtils.cpp
    src/ImageFiles.cpp
    src/YamlHelpers.cpp
    src/SafetyMapFiles.cpp
    src/Trajectory.cpp
    src/Params.cpp
    src/Allocator.cpp
    src/RawlogWriter.cpp
    src/register.cpp
  PUBLIC_DEPS mrpt::poses mrpt::containers mrpt::config mrpt::obs mrpt::io mrpt::serialization opencv_core
  PRIVATE_DEPS opencv_imgcodecs opencv_imgproc)
