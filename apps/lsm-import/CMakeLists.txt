lsm_add_app(lsm-import SOURCES main.cpp DEPS lsm::importer)
target_compile_definitions(lsm-import PRIVATE LSM_DEFAULT_IMPORT_INI="${PROJECT_SOURCE_DIR}/config/import.ini")
target_compile_definitions(lsm-import PRIVATE LSM_VERSION="${PROJECT_VERSION}")
