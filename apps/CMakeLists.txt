add_subdirectory(lsm-eval)
add_subdirectory(lsm-sim)
add_subdirectory(lsm-build)
