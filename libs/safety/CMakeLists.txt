lsm_add_library(safety
  SOURCES
    src/SafetyParameters.cpp
    src/ExtractColumns.cpp
    src/Segmentation.cpp
    src/Regions.cpp
    src/Labelling.cpp
    src/ReachMemory.cpp
    src/ProjectionRules.cpp
    src/MotionFusion.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::core lsm::maps Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
