add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(stereo)
add_subdirectory(pose)
add_subdirectory(maps)
add_subdirectory(safety)
add_subdirectory(pipeline)

# lsm::all: every library plus lsm::registerAllClasses() (libs/all/include/lsm/registerAllClasses.h).
add_library(lsm_all INTERFACE)
target_include_directories(lsm_all INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/all/include)
target_link_libraries(lsm_all INTERFACE lsm::core lsm::sim lsm::eval lsm::stereo lsm::pose lsm::maps lsm::safety lsm::pipeline)
add_library(lsm::all ALIAS lsm_all)
