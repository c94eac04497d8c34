lsm_add_app(lsm-build SOURCES main.cpp DEPS lsm::all lsm::pipeline)
target_compile_definitions(lsm-build PRIVATE LSM_DEFAULT_BUILD_INI="${PROJECT_SOURCE_DIR}/config/build-cs.ini")
target_compile_definitions(lsm-build PRIVATE LSM_VERSION="${PROJECT_VERSION}")
