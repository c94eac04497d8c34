lsm_add_library(pipeline
  SOURCES
    src/RawlogSource.cpp
    src/PrefetchingSource.cpp
    src/StageTimer.cpp
    src/MapBuilder.cpp
    src/MapBuilder_frame.cpp
    src/MapBuilder_output.cpp
    src/BuildApp.cpp
    src/BuildReport.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::core lsm::maps lsm::safety lsm::stereo lsm::pose mrpt::obs
  PRIVATE_DEPS Threads::Threads lsm::eval lsm::sim lsm::motion mrpt::opengl nlohmann_json::nlohmann_json opencv_imgcodecs opencv_imgproc)
