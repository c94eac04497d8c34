add_subdirectory(lsm-eval)
add_subdirectory(lsm-sim)
