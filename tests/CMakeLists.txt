# Unit tests: the files tests/<topic>/test_<name>.cpp of one topic make one Boost.Test program
# unit_<topic> (shared-library Boost.Test, precompiled headers shared by every test program);
# each file's cases sit in the suite test_<name> (scripts/wrap-test-suite), and ctest runs
# each file alone as unit.<topic>.<name> (label `unit`). Reference values live in tables under
# tests/data/, each with its source stated in the file.

add_library(walters_test_support INTERFACE)
target_include_directories(walters_test_support INTERFACE
  "${CMAKE_CURRENT_SOURCE_DIR}/support" "${PROJECT_SOURCE_DIR}/validation/support")
# With WALTERS_SANITIZE_TESTS the tests link the sanitized copy of the library and are
# sanitized themselves (cmake/WaltersHelpers.cmake); the examples below keep `walters`.
if(WALTERS_SANITIZE_TESTS AND NOT WALTERS_SANITIZE)
  target_link_libraries(walters_test_support INTERFACE walters_sanitized Boost::unit_test_framework)
else()
  target_link_libraries(walters_test_support INTERFACE walters Boost::unit_test_framework)
endif()
target_compile_definitions(walters_test_support INTERFACE
  BOOST_TEST_DYN_LINK WALTERS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The precompiled header every Boost.Test program reuses (one compile for all of them).
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/pch_donor.cpp" "// precompiled-header donor\n")
add_library(walters_test_pch OBJECT "${CMAKE_CURRENT_BINARY_DIR}/pch_donor.cpp")
target_link_libraries(walters_test_pch PRIVATE walters_test_support)
target_precompile_headers(walters_test_pch PRIVATE <boost/test/unit_test.hpp> <Eigen/Dense>
  <cmath> <complex> <numbers> <random> <string> <vector> <limits> <algorithm>)
walters_set_warnings(walters_test_pch)
walters_set_test_optimisation(walters_test_pch)
if(WALTERS_SANITIZE_TESTS AND NOT WALTERS_SANITIZE)
  walters_set_sanitizers(walters_test_pch)
endif()

file(GLOB WALTERS_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp")
set(topics "")
foreach(source IN LISTS WALTERS_UNIT_TESTS)
  get_filename_component(dir "${source}" DIRECTORY)
  get_filename_component(topic "${dir}" NAME)
  list(APPEND topics ${topic})
  list(APPEND sources_${topic} "${source}")
endforeach()
list(REMOVE_DUPLICATES topics)
foreach(topic IN LISTS topics)
  walters_add_boost_test_program(unit_${topic} unit.${topic} unit ${sources_${topic}})
endforeach()

# SLICOT (libslicot-dev) as an independent reference for the CARE and Lyapunov solvers.
find_library(WALTERS_SLICOT_LIBRARY slicot REQUIRED)
target_link_libraries(unit_control PRIVATE "${WALTERS_SLICOT_LIBRARY}")

# The installed CMake package works for a downstream project (label `package`).
add_test(NAME package.find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package
          -DWORK_DIR=${PROJECT_BINARY_DIR}/package-test -DGENERATOR=${CMAKE_GENERATOR}
          -DSANITIZE=${WALTERS_SANITIZE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run.cmake)
set_tests_properties(package.find_package PROPERTIES LABELS package)

add_subdirectory(examples)

walters_single_threaded_blas_tests()
