find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(maps)
add_subdirectory(safety)
add_subdirectory(stereo)
