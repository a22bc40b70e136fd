# Documentation: Doxygen (MathJax from Debian's libjs-mathjax, no CDN). Target `docs`
# regenerates the audit first, so the audit report and the figures are part of the site.
option(WALTERS_DOCS_WARN_AS_ERROR "Fail the docs build on any Doxygen warning" OFF)
find_package(Doxygen QUIET)
set(WALTERS_MATHJAX_DIR "/usr/share/javascript/mathjax" CACHE PATH "Offline MathJax 2 (libjs-mathjax)")

if(NOT DOXYGEN_FOUND)
  add_custom_target(docs COMMAND ${CMAKE_COMMAND} -E echo "docs: doxygen is not installed (apt-get install doxygen libjs-mathjax)" COMMAND ${CMAKE_COMMAND} -E false)
  return()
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
    "# CARE speed against SciPy {#benchmark_care}\n\nNot measured in this build: run "
    "`scripts/benchmark-care --build <optimised build> --out ${WALTERS_DOCS_GENERATED}/benchmark_care.md` "
    "(needs the benchmarks and python3-scipy), then rebuild the docs.\n")
endif()

configure_file(Doxyfile.in "${WALTERS_DOCS_OUT}/Doxyfile" @ONLY)
add_custom_target(docs
  COMMAND ${CMAKE_COMMAND} -E make_directory "${WALTERS_DOCS_OUT}/html"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "${WALTERS_MATHJAX_DIR}" "${WALTERS_DOCS_OUT}/html/mathjax"
  COMMAND ${DOXYGEN_EXECUTABLE} "${WALTERS_DOCS_OUT}/Doxyfile"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
  COMMENT "Doxygen -> ${WALTERS_DOCS_OUT}/html/index.html"
  VERBATIM)
if(TARGET coverage)
  add_dependencies(docs coverage)
endif()
