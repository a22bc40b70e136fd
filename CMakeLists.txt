cmake_minimum_required(VERSION 3.25)
project(walters
  VERSION 0.1.0
  DESCRIPTION "Verification-grade reference implementation of Walters (MIT S.M. thesis, 1993)"
  LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WALTERS_BUILD_TESTS "Build unit tests, derivation checks and validation checks" ON)
option(WALTERS_BUILD_VALIDATION "Build the validation programs and the audit runner" ON)
option(WALTERS_BUILD_BENCHMARKS "Build Google Benchmark programs (if the library is found)" ON)
option(WALTERS_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(WALTERS_SANITIZE_TESTS
       "Also build a sanitized copy of the library (walters_sanitized, ASan + UBSan) and run the unit tests and derivation checks, sanitized, against it"
       OFF)
set(WALTERS_AUDIT_DIR "${PROJECT_BINARY_DIR}/audit" CACHE PATH
    "Where the audit runner writes audit.json, audit.md and figures/")

include(GNUInstallDirs)
include(cmake/WaltersHelpers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
# LAPACK kernels (dgees, dgeev, dgesdd, dtrsyl, ...) through LAPACKE, and LAPACK itself for
# the one auxiliary routine LAPACKE does not wrap (dlahqr); on Debian the lapack pkg-config
# file resolves to the optimised LAPACK/BLAS (OpenBLAS).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke lapack)

add_subdirectory(reference)

if(WALTERS_BUILD_TESTS OR WALTERS_BUILD_VALIDATION)
  enable_testing()
endif()

if(WALTERS_BUILD_VALIDATION)
  find_package(nlohmann_json 3 REQUIRED)
  add_subdirectory(validation)
endif()

if(WALTERS_BUILD_TESTS)
  find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
  add_subdirectory(tests)
  add_subdirectory(derivations)
endif()

if(WALTERS_BUILD_BENCHMARKS)
  add_subdirectory(tests/benchmarks)
endif()

add_subdirectory(docs)
