lsm_add_app(lsm-sim SOURCES main.cpp DEPS lsm::all)
target_compile_definitions(lsm-sim PRIVATE LSM_DEFAULT_SIM_INI="${PROJECT_SOURCE_DIR}/config/sim.ini")
target_compile_definitions(lsm-sim PRIVATE LSM_VERSION="${PROJECT_VERSION}")
