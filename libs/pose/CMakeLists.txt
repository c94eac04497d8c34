lsm_add_library(pose
  SOURCES
    src/ScanGeometry.cpp
    src/TrajectoryError.cpp
    src/IcpConfig.cpp
    src/PoseParameters.cpp
    src/LaserIcpSlam.cpp
    src/StockIcpSlam.cpp
    src/PoseEstimator.cpp
    src/PoseEstimatorSources.cpp
    src/PoseReport.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::core mrpt::obs mrpt::poses mrpt::config mrpt::system nlohmann_json::nlohmann_json
  PRIVATE_DEPS mrpt::slam mrpt::maps Eigen3::Eigen)
