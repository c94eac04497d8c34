find_package(mrpt-gui REQUIRED)
lsm_add_app(lsm-live SOURCES main.cpp LiveView.cpp DEPS lsm::all lsm::live mrpt::gui opencv_imgproc)
target_compile_definitions(lsm-live PRIVATE LSM_VERSION="${PROJECT_VERSION}")
