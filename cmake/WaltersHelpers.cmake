# Shared build settings for every target of the project.

# walters_set_warnings(<target>): the project's warning set. Warnings become errors when
# CMAKE_COMPILE_WARNING_AS_ERROR is ON (CI sets it).
function(walters_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(WALTERS_SANITIZE)
    # GCC 12 reports -Wmaybe-uninitialized false positives inside libstdc++ (std::regex,
    # std::function) once ASan instruments the code; they are not in the project's code.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# walters_add_boost_test(<target> <source> <test name> <label>): one Boost.Test program
# (shared-library variant, via walters_test_support) registered with ctest.
function(walters_add_boost_test target source test_name label)
  add_executable(${target} "${source}")
  target_link_libraries(${target} PRIVATE walters_test_support)
  walters_set_warnings(${target})
  add_test(NAME ${test_name} COMMAND ${target} --log_level=message --report_level=short)
  set_tests_properties(${test_name} PROPERTIES LABELS ${label})
endfunction()

# Optimisation level of the programs that check results but time nothing (unit tests,
# derivation checks): lower than the library's, since they compile far more code than they
# run. Only for optimised builds; a Debug build keeps its own flags.
set(WALTERS_TEST_OPTIMISATION "-O1" CACHE STRING
    "Optimisation flag for unit tests and derivation checks in optimised builds")
# At -O1, GCC 12 reports -Wmaybe-uninitialized false positives inside Eigen's DenseStorage
# wherever a comma-initialised matrix ((MatrixXd(2, 2) << ...).finished()) is copied; tests
# build hundreds of such literals. The library and the validation programs keep the warning.
function(walters_set_test_optimisation target)
  target_compile_options(${target} PRIVATE
    $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:${WALTERS_TEST_OPTIMISATION}>
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endfunction()

# walters_add_boost_test_program(<target> <ctest prefix> <label> <source>...): one Boost.Test
# program from several files, each holding its cases in BOOST_AUTO_TEST_SUITE(<file stem>)
# (scripts/wrap-test-suite); registers <ctest prefix>.<file stem> per file. The program's
# main is generated; the sources reuse the precompiled header of walters_test_pch.
function(walters_add_boost_test_program target prefix label)
  set(main "${CMAKE_CURRENT_BINARY_DIR}/${target}_main.cpp")
  file(WRITE "${main}.in" "#define BOOST_TEST_MODULE ${target}\n#include <boost/test/unit_test.hpp>\n")
  configure_file("${main}.in" "${main}" COPYONLY)
  add_executable(${target} "${main}" ${ARGN})
  # The main defines BOOST_TEST_MODULE before Boost.Test is first included: no precompiled
  # header, and never merged into a unity translation unit.
  set_source_files_properties("${main}" PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                                                   SKIP_UNITY_BUILD_INCLUSION ON)
  target_link_libraries(${target} PRIVATE walters_test_support)
  target_precompile_headers(${target} REUSE_FROM walters_test_pch)
  walters_set_warnings(${target})
  walters_set_test_optimisation(${target})
  foreach(source IN LISTS ARGN)
    get_filename_component(stem "${source}" NAME_WE)
    file(STRINGS "${source}" opened REGEX "^BOOST_AUTO_TEST_SUITE\\(${stem}\\)")
    if(NOT opened)
      message(FATAL_ERROR "${source}: its cases must sit in BOOST_AUTO_TEST_SUITE(${stem}); "
                          "run scripts/wrap-test-suite ${source}")
    endif()
    add_test(NAME ${prefix}.${stem}
             COMMAND ${target} --run_test=${stem} --log_level=message --report_level=short)
    set_tests_properties(${prefix}.${stem} PROPERTIES LABELS ${label})
  endforeach()
endfunction()
