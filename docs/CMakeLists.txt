# Documentation: Doxygen with MathJax 2 copied from Debian's libjs-mathjax into the output
# (the folder works when copied anywhere, without a network). Target `docs` regenerates the
# audit first, so the audit report and the figures are part of the site; scripts/docs-pages
# writes the generated pages before Doxygen and links erratum ids and program paths after it;
# with WALTERS_DOCS_RENDER_CHECK, scripts/check-docs-render then loads every page with maths
# from a copy of the folder in headless Chromium and fails on any MathJax error.
option(WALTERS_DOCS_WARN_AS_ERROR "Fail the docs build on any Doxygen warning" OFF)
option(WALTERS_DOCS_RENDER_CHECK "Check every formula of the built docs in headless Chromium" OFF)
find_package(Doxygen QUIET)
find_package(Python3 COMPONENTS Interpreter QUIET)
set(WALTERS_MATHJAX_DIR "/usr/share/javascript/mathjax" CACHE PATH "Offline MathJax 2 (libjs-mathjax)")

# A \thesiseq-tagged function that no unit test calls fails this test (label `unit`).
if(Python3_FOUND AND WALTERS_BUILD_TESTS)
  add_test(NAME unit.docs.tagged_functions_tested
           COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/docs-pages" untested
                   --source "${PROJECT_SOURCE_DIR}")
  set_tests_properties(unit.docs.tagged_functions_tested PROPERTIES LABELS unit)
endif()

# The render check must be able to fail: on a fixture folder with a bad formula, a broken link,
# an unlinked erratum id and an external script it must report each (label `docs`).
find_program(WALTERS_CHROMIUM NAMES chromium chromium-browser)
if(Python3_FOUND AND WALTERS_BUILD_TESTS AND WALTERS_CHROMIUM AND EXISTS "${WALTERS_MATHJAX_DIR}/MathJax.js")
  add_test(NAME docs.render_check_selftest
           COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/check-docs-render"
                   --self-test "${WALTERS_MATHJAX_DIR}" --chromium "${WALTERS_CHROMIUM}")
  set_tests_properties(docs.render_check_selftest PROPERTIES LABELS docs TIMEOUT 600)
endif()

if(NOT DOXYGEN_FOUND OR NOT Python3_FOUND)
  add_custom_target(docs COMMAND ${CMAKE_COMMAND} -E echo "docs: doxygen or python3 is not installed (apt-get install doxygen libjs-mathjax python3)" COMMAND ${CMAKE_COMMAND} -E false)
  return()
endif()
if(WALTERS_DOCS_RENDER_CHECK AND NOT WALTERS_CHROMIUM)
  message(FATAL_ERROR "WALTERS_DOCS_RENDER_CHECK needs chromium (apt-get install chromium)")
endif()

set(WALTERS_DOCS_OUT "${PROJECT_BINARY_DIR}/docs")
set(WALTERS_DOCS_GENERATED "${PROJECT_BINARY_DIR}/docs/generated")
if(WALTERS_DOCS_WARN_AS_ERROR)
  set(WALTERS_DOCS_WARN_AS_ERROR FAIL_ON_WARNINGS)
else()
  set(WALTERS_DOCS_WARN_AS_ERROR NO)
endif()

# One \example block per test, derivation check and validation program, so that every
# documented function lists the programs that exercise it.
file(GLOB_RECURSE example_sources RELATIVE "${PROJECT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/tests/*/test_*.cpp"
  "${PROJECT_SOURCE_DIR}/derivations/checks/check_*.cpp"
  "${PROJECT_SOURCE_DIR}/validation/programs/*.cpp")
set(examples "/** \\file\n * Index of the test, derivation-check and validation programs (generated).\n */\n")
foreach(path IN LISTS example_sources)
  if(path MATCHES "^tests/(.*)$")
    set(name "${CMAKE_MATCH_1}")
    set(kind "Unit test")
  elseif(path MATCHES "^derivations/checks/(.*)$")
    set(name "${CMAKE_MATCH_1}")
    set(kind "Derivation check")
  else()
    string(REGEX REPLACE "^validation/programs/" "" name "${path}")
    set(kind "Validation program (audit)")
  endif()
  string(APPEND examples "/** \\example ${name}\n * ${kind}: `${path}`.\n */\n")
endforeach()
file(WRITE "${WALTERS_DOCS_GENERATED}/examples.dox" "${examples}")

# The CARE benchmark page (scripts/benchmark-care overwrites this placeholder with a measurement).
if(NOT EXISTS "${WALTERS_DOCS_GENERATED}/benchmark_care.md")
  file(WRITE "${WALTERS_DOCS_GENERATED}/benchmark_care.md"
    "# CARE speed against SciPy {#benchmark_care}\n\nThis page holds the measurement of "
    "`scripts/benchmark-care`, which times walters::control::solve_care() against SciPy's "
    "`solve_continuous_are` on the same matrices. CI writes it before building the docs; in "
    "another build, configure with `-DWALTERS_BUILD_BENCHMARKS=ON`, build, and run "
    "`scripts/benchmark-care --build <build folder> --out <build folder>/docs/generated/benchmark_care.md` "
    "(needs python3-scipy) before the docs target.\n")
endif()

if(NOT EXISTS "${WALTERS_DOCS_GENERATED}/benchmark_sweep.md")
  file(WRITE "${WALTERS_DOCS_GENERATED}/benchmark_sweep.md"
    "# Sweep throughput of walters run {#benchmark_sweep}\n\nThis page holds the measurement of "
    "`scripts/benchmark-sweep`, which times a sweep of the towed case through the `walters` command "
    "and the benchmarks bench_cli_sweep and bench_lqr_margins. CI writes it before building the docs; "
    "in another build, configure with `-DWALTERS_BUILD_BENCHMARKS=ON`, build, and run "
    "`scripts/benchmark-sweep --build <build folder>` before the docs target.\n")
endif()

configure_file(Doxyfile.in "${WALTERS_DOCS_OUT}/Doxyfile" @ONLY)
set(html "${WALTERS_DOCS_OUT}/html")
# The accuracy figures of derivations/lqr.md and nonplanar_lattice.md: the CARE and non-planar
# lattice tests record what they reach
# (tests/support/measurements.hpp) into measurements.tsv, which scripts/docs-pages reads.
set(measurements "${WALTERS_DOCS_GENERATED}/measurements.tsv")
set(measure "")
if(TARGET unit_control)
  set(measure
      COMMAND ${CMAKE_COMMAND} -E make_directory "${WALTERS_DOCS_GENERATED}"
      COMMAND ${CMAKE_COMMAND} -E rm -f "${measurements}"
      COMMAND ${CMAKE_COMMAND} -E env "WALTERS_MEASUREMENTS=${measurements}" OPENBLAS_NUM_THREADS=1
              $<TARGET_FILE:unit_control> --run_test=test_care,test_care_hard,test_care_properties
              --log_level=nothing --report_level=no)
endif()
if(TARGET unit_aero)
  list(APPEND measure
       COMMAND ${CMAKE_COMMAND} -E env "WALTERS_MEASUREMENTS=${measurements}" OPENBLAS_NUM_THREADS=1
               $<TARGET_FILE:unit_aero> --run_test=test_nonplanar_lattice --log_level=nothing --report_level=no)
endif()
# The worked examples of the derivation pages (tests/examples): their printed output goes on the
# pages (@example-output:NAME@).
set(example_outputs "${WALTERS_DOCS_GENERATED}/examples")
set(run_examples "")
if(TARGET walters_examples)
  set(run_examples
      COMMAND ${CMAKE_COMMAND} -E rm -rf "${example_outputs}"
      COMMAND ${CMAKE_COMMAND} -E env OPENBLAS_NUM_THREADS=1 $<TARGET_FILE:walters_examples> --all "${example_outputs}")
endif()
set(render_check "")
if(WALTERS_DOCS_RENDER_CHECK)
  set(render_check COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/check-docs-render"
                           "${html}" --chromium "${WALTERS_CHROMIUM}")
endif()
add_custom_target(docs
  ${measure}
  ${run_examples}
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/docs-pages" pages
          --source "${PROJECT_SOURCE_DIR}" --audit "${WALTERS_AUDIT_DIR}" --out "${WALTERS_DOCS_GENERATED}"
          --measurements "${measurements}" --examples "${example_outputs}"
  # An older build tree may hold html/mathjax as a symlink into the system: remove the link only.
  COMMAND ${CMAKE_COMMAND} -E rm -rf "${html}/mathjax"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${html}/mathjax"
  COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOXYFILE=${WALTERS_DOCS_OUT}/Doxyfile
          -DLOG=${WALTERS_DOCS_OUT}/doxygen-warnings.log -P "${PROJECT_SOURCE_DIR}/cmake/RunDoxygen.cmake"
  COMMAND ${CMAKE_COMMAND} -E copy "${WALTERS_MATHJAX_DIR}/MathJax.js" "${html}/mathjax/"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${WALTERS_MATHJAX_DIR}/extensions" "${html}/mathjax/extensions"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${WALTERS_MATHJAX_DIR}/jax/input/TeX" "${html}/mathjax/jax/input/TeX"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${WALTERS_MATHJAX_DIR}/jax/output/HTML-CSS" "${html}/mathjax/jax/output/HTML-CSS"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${WALTERS_MATHJAX_DIR}/jax/element" "${html}/mathjax/jax/element"
  COMMAND ${CMAKE_COMMAND} -E copy_directory "${WALTERS_MATHJAX_DIR}/fonts/HTML-CSS" "${html}/mathjax/fonts/HTML-CSS"
  COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/docs-pages" html
          --source "${PROJECT_SOURCE_DIR}" --audit "${WALTERS_AUDIT_DIR}" --html "${html}"
  ${render_check}
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  COMMENT "Doxygen -> ${html}/index.html"
  VERBATIM)
if(TARGET coverage)
  add_dependencies(docs coverage)
endif()
if(TARGET unit_control)
  add_dependencies(docs unit_control)
endif()
if(TARGET unit_aero)
  add_dependencies(docs unit_aero)
endif()
if(TARGET walters_examples)
  add_dependencies(docs walters_examples)
endif()

walters_single_threaded_blas_tests()
