find_package(benchmark REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.stereo.txt)
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE lsm::all benchmark::benchmark)
target_compile_definitions(bench_sim PRIVATE LSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lsm_apply_common_options(bench_sim)

# bench_voxels: CLogOddsVoxelMap insertion vs OctoMap and MRPT's COccupancyGridMap3D (same run).
# bench_pipeline: the whole CS pipeline (MapBuilder) per stage at 640x480.
# Both simulate their rawlog with lsm-sim at start (BenchCommon.h).
find_package(octomap REQUIRED)
foreach(b bench_voxels bench_pipeline)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE lsm::all benchmark::benchmark mrpt::maps mrpt::obs nlohmann_json::nlohmann_json opencv_core)
  target_compile_definitions(${b} PRIVATE LSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LSM_SIM_BIN="$<TARGET_FILE:lsm-sim>")
  add_dependencies(${b} lsm-sim)
  lsm_apply_common_options(${b})
endforeach()
target_include_directories(bench_voxels SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(bench_voxels PRIVATE ${OCTOMAP_LIBRARIES})

# bench_motion: the motion-cue drop-off detector per step at 640x480 (frames rendered in-process).
add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE lsm::all benchmark::benchmark nlohmann_json::nlohmann_json opencv_imgproc opencv_ximgproc)
target_compile_definitions(bench_motion PRIVATE LSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LSM_SIM_BIN="$<TARGET_FILE:lsm-sim>")
lsm_apply_common_options(bench_motion)
