lsm_add_library(safety
  SOURCES
    src/SafetyParameters.cpp
    src/ExtractColumns.cpp
    src/Segmentation.cpp
    src/Regions.cpp
    src/Labelling.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::core lsm::maps
  PRIVATE_DEPS Eigen3::Eigen)
