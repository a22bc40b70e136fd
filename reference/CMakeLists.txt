# The library: one translation unit per thesis concept, grouped by topic folder.
file(GLOB_RECURSE WALTERS_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
file(GLOB_RECURSE WALTERS_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/include/walters/*.hpp")

# walters_define_library(<name>): the library target from every source, with its include
# folders, dependencies, precompiled header and unity groups.
function(walters_define_library name)
  add_library(${name} ${WALTERS_SOURCES} ${WALTERS_HEADERS})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC Eigen3::Eigen Boost::headers PRIVATE PkgConfig::LAPACKE)
  # Eigen and the standard library parsed once for the whole library (compile time: issue 10).
  target_precompile_headers(${name} PRIVATE <Eigen/Dense> <complex> <string> <vector> <cmath>
                                            <limits> <algorithm> <stdexcept>)
  target_compile_features(${name} PUBLIC cxx_std_20)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # In a unity build (the presets' default: CMAKE_UNITY_BUILD), one translation unit per topic
  # folder: Eigen's templates are instantiated once per topic instead of once per file, and the
  # seven topics still compile in parallel. File-local names must then be unique within a topic.
  if(CMAKE_UNITY_BUILD)
    set_target_properties(${name} PROPERTIES UNITY_BUILD_MODE GROUP)
    foreach(source IN LISTS WALTERS_SOURCES)
      file(RELATIVE_PATH rel "${CMAKE_CURRENT_SOURCE_DIR}/src" "${source}")
      string(REGEX MATCH "^[^/]+/" topic "${rel}")
      if(topic STREQUAL "")
        set(topic "core")
      endif()
      string(REPLACE "/" "" topic "${topic}")
      set_source_files_properties("${source}" PROPERTIES UNITY_GROUP "walters_${topic}")
    endforeach()
  endif()
  walters_set_warnings(${name})
endfunction()

walters_define_library(walters)
add_library(walters::walters ALIAS walters)

# The sanitized copy (WALTERS_SANITIZE_TESTS, the ci preset): the same sources with
# AddressSanitizer + UndefinedBehaviorSanitizer at WALTERS_SANITIZED_OPTIMISATION; the unit
# tests and derivation checks link it, every other program links `walters`. It is not installed.
# -O0 (measured on the control topic, the largest: Clang compiles it with ASan in 40 % of the
# -O1 time; the sanitized tests then take about twice the CPU time, less in all than -O1's
# compile).
set(WALTERS_SANITIZED_OPTIMISATION "-O0" CACHE STRING
    "Optimisation flag of the sanitized copy of the library (WALTERS_SANITIZE_TESTS)")
if(WALTERS_SANITIZE_TESTS AND NOT WALTERS_SANITIZE)
  walters_define_library(walters_sanitized)
  walters_set_sanitizers(walters_sanitized)
  target_compile_options(walters_sanitized PRIVATE ${WALTERS_SANITIZED_OPTIMISATION})
endif()

install(TARGETS walters EXPORT waltersTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/walters DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT waltersTargets NAMESPACE walters:: FILE waltersTargets.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walters)

include(CMakePackageConfigHelpers)
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/waltersConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/waltersConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walters)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/waltersConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/waltersConfig.cmake"
              "${PROJECT_BINARY_DIR}/waltersConfigVersion.cmake"
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/walters)
