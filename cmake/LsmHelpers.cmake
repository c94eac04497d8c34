# One helper per kind of target: every lsm library, app and test goes through these,
# so C++17, warnings, include dirs and the lsm:: alias are applied in one place.

function(lsm_apply_common_options target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

# lsm_add_library(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds libs/<name> as shared library lsm_<name>, alias lsm::<name>; public headers in include/.
function(lsm_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target lsm_${name})
  add_library(${target} SHARED ${ARG_SOURCES})
  add_library(lsm::${name} ALIAS ${target})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  lsm_apply_common_options(${target})
endfunction()

# lsm_add_app(<binary-name> SOURCES ... DEPS ...)
function(lsm_add_app name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} lsm::tclap)
  lsm_apply_common_options(${name})
endfunction()

# lsm_add_test(<name> SOURCES ... DEPS ...): a GoogleTest binary registered with ctest.
# Test data paths come from compile definitions, never from the working directory. The Middlebury
# pairs (2.5 MB, provenance in tests/shared/data/README.md) are a copy of ../shared/data kept in the
# repository, so a clone anywhere runs every test.
function(lsm_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/test_main.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest)
  target_compile_definitions(${name} PRIVATE
    LSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LSM_BINARY_DIR="${PROJECT_BINARY_DIR}"
    LSM_SHARED_DIR="${PROJECT_SOURCE_DIR}/tests/shared")
  lsm_apply_common_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${ARG_PROPERTIES})
endfunction()
