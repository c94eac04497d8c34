# The live data source: MRPT hardware drivers (the only library that links mrpt::hwdrivers, DESIGN §3).
find_package(mrpt-hwdrivers REQUIRED)
lsm_add_library(live
  SOURCES
    src/CRawlogReplaySensor.cpp
    src/LiveRecorder.cpp
    src/LiveRunner.cpp
    src/LiveRunner_run.cpp
    src/LiveApp.cpp
    src/register.cpp
  PUBLIC_DEPS lsm::pipeline mrpt::hwdrivers
  PRIVATE_DEPS lsm::core Threads::Threads)
