# Worked examples of the derivation pages: every tests/examples/example_<name>.cpp registers one
# example (example.hpp); together they make the program walters_examples, and ctest runs each as
# example.<name> (label `example`). The docs build runs them all and puts each printed output
# on its page (@example-output:<name>@ in derivations/*.md, scripts/docs-pages).
# exercises.cpp checks the answer of every exercise printed in derivations/*.md against the
# library (ctest example.exercises).

file(GLOB WALTERS_EXAMPLES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/example_*.cpp")
add_executable(walters_examples main.cpp ${WALTERS_EXAMPLES})
target_link_libraries(walters_examples PRIVATE walters)
walters_set_warnings(walters_examples)
walters_set_test_optimisation(walters_examples)
foreach(source IN LISTS WALTERS_EXAMPLES)
  get_filename_component(stem "${source}" NAME_WE)
  string(REGEX REPLACE "^example_" "" name "${stem}")
  file(STRINGS "${source}" registered REGEX "^WALTERS_EXAMPLE\\(${name}\\)")
  if(NOT registered)
    message(FATAL_ERROR "${source}: must register WALTERS_EXAMPLE(${name})")
  endif()
  add_test(NAME example.${name} COMMAND walters_examples ${name})
  set_tests_properties(example.${name} PROPERTIES LABELS example)
endforeach()

walters_add_boost_test_program(walters_exercises example example exercises.cpp)
target_compile_definitions(walters_exercises PRIVATE WALTERS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

walters_single_threaded_blas_tests()
