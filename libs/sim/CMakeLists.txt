lsm_add_library(sim
  SOURCES
    src/ConvexSolid.cpp
    src/Texture.cpp
    src/SceneLoader.cpp
    src/SceneObjects.cpp
    src/SceneIndex.cpp
    src/SimParameters.cpp
    src/Route.cpp
    src/StereoRenderer.cpp
    src/SensorSimulators.cpp
    src/GroundTruth.cpp
    src/DropOffs.cpp
    src/DisparityTruth.cpp
    src/Simulator.cpp
    src/SimApp.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::core mrpt::obs mrpt::poses Eigen3::Eigen opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json Threads::Threads)
