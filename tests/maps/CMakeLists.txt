lsm_add_test(test_maps
  SOURCES test_CLogOddsVoxelMap.cpp test_CSafetyGridMap.cpp test_MapsFromIni.cpp test_CEvidenceVoxelMap.cpp test_CMotionDropOffGrid.cpp
  DEPS lsm::all mrpt::opengl opencv_imgcodecs)
