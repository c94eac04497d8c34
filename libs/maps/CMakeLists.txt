lsm_add_library(maps
  SOURCES
    src/CLogOddsVoxelMap.cpp
    src/CLogOddsVoxelMap_insert.cpp
    src/CLogOddsVoxelMap_io.cpp
    src/CEvidenceVoxelMap.cpp
    src/CEvidenceVoxelMap_io.cpp
    src/CSafetyGridMap.cpp
    src/CSafetyGridMap_io.cpp
    src/CMotionDropOffGrid.cpp
    src/CMotionDropOffGrid_io.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::core mrpt::maps mrpt::obs
  PRIVATE_DEPS mrpt::opengl opencv_core opencv_imgcodecs)
