# Validation programs (one per table, figure or section group) and the audit runner.
#
# Every validation/programs/<name>.cpp becomes the program walters_validate_<name>, which
# recomputes the ledger rows whose `program` column is <name>. The `audit` target runs them
# all and then the runner; ctest runs each one as a check (label `validation`).

set(WALTERS_LEDGER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/ledger")
set(WALTERS_ERRATA_MD "${PROJECT_SOURCE_DIR}/docs/errata.md")
set(WALTERS_ITEMS_TSV "${PROJECT_SOURCE_DIR}/docs/coverage/thesis_items.tsv")
set(WALTERS_ERRATA_TSV "${CMAKE_CURRENT_SOURCE_DIR}/errata.tsv")
set(WALTERS_CLAIMS_TSV "${CMAKE_CURRENT_SOURCE_DIR}/claims.tsv")
set(WALTERS_CONCLUSIONS_TSV "${CMAKE_CURRENT_SOURCE_DIR}/conclusions.tsv")

add_library(walters_audit_support STATIC support/audit.cpp)
target_include_directories(walters_audit_support PUBLIC support)
target_link_libraries(walters_audit_support PUBLIC walters nlohmann_json::nlohmann_json)
target_compile_definitions(walters_audit_support PUBLIC
  WALTERS_LEDGER_DIR="${WALTERS_LEDGER_DIR}"
  WALTERS_ERRATA_MD="${WALTERS_ERRATA_MD}"
  WALTERS_ITEMS_TSV="${WALTERS_ITEMS_TSV}"
  WALTERS_ERRATA_TSV="${WALTERS_ERRATA_TSV}"
  WALTERS_CLAIMS_TSV="${WALTERS_CLAIMS_TSV}"
  WALTERS_CONCLUSIONS_TSV="${WALTERS_CONCLUSIONS_TSV}"
  WALTERS_DEFAULT_AUDIT_DIR="${WALTERS_AUDIT_DIR}"
  WALTERS_VALIDATION_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  WALTERS_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases")
walters_set_warnings(walters_audit_support)
walters_set_validation_optimisation(walters_audit_support)
# Eigen, nlohmann-json and the audit session parsed once for every validation program.
target_precompile_headers(walters_audit_support PRIVATE <Eigen/Dense> <nlohmann/json.hpp>
  "${CMAKE_CURRENT_SOURCE_DIR}/support/audit.hpp" <cmath> <string> <vector> <complex>)

add_executable(walters_audit_runner support/audit_runner.cpp)
target_link_libraries(walters_audit_runner PRIVATE walters_audit_support)
target_precompile_headers(walters_audit_runner REUSE_FROM walters_audit_support)
walters_set_warnings(walters_audit_runner)
walters_set_validation_optimisation(walters_audit_runner)

add_subdirectory(cli) # the `walters` command and the case files the programs read

find_program(WALTERS_ENV env REQUIRED)
file(GLOB WALTERS_VALIDATION_PROGRAMS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/programs/*.cpp")
set(audit_steps "")
add_custom_target(audit_clean_records
  COMMAND ${CMAKE_COMMAND} -E rm -rf "${WALTERS_AUDIT_DIR}/records" VERBATIM)
set(check_dir "${PROJECT_BINARY_DIR}/ctest-audit")
foreach(source IN LISTS WALTERS_VALIDATION_PROGRAMS)
  get_filename_component(name "${source}" NAME_WE)
  set(target walters_validate_${name})
  add_executable(${target} "${source}")
  target_link_libraries(${target} PRIVATE walters_audit_support walters_case)
  target_precompile_headers(${target} REUSE_FROM walters_audit_support)
  walters_set_warnings(${target})
  walters_set_validation_optimisation(${target})
  # One target per program, so that `ninja audit` runs the programs in parallel.
  # Single-threaded OpenBLAS: small matrices, and ninja runs the programs side by side
  # (coreutils env: `cmake -E env` would cost 30 ms of CPU per program).
  add_custom_target(audit_${name}
                    COMMAND ${WALTERS_ENV} OPENBLAS_NUM_THREADS=1 $<TARGET_FILE:${target}>
                            --out "${WALTERS_AUDIT_DIR}"
                    WORKING_DIRECTORY "${PROJECT_BINARY_DIR}" VERBATIM)
  add_dependencies(audit_${name} audit_clean_records ${target})
  list(APPEND audit_steps audit_${name})
  add_test(NAME validation.${name} COMMAND ${target} --out "${check_dir}")
  set_tests_properties(validation.${name} PROPERTIES LABELS validation FIXTURES_SETUP audit_records
                                                     FIXTURES_REQUIRED audit_clean)
endforeach()

add_custom_target(audit
  COMMAND walters_audit_runner --out "${WALTERS_AUDIT_DIR}"
  WORKING_DIRECTORY "${PROJECT_BINARY_DIR}"
  COMMENT "Recomputed every ledgered thesis value into ${WALTERS_AUDIT_DIR}"
  VERBATIM USES_TERMINAL)
add_dependencies(audit walters_audit_runner ${audit_steps})

add_test(NAME validation.clean COMMAND ${CMAKE_COMMAND} -E rm -rf "${check_dir}/records")
set_tests_properties(validation.clean PROPERTIES LABELS validation FIXTURES_SETUP audit_clean)
add_test(NAME validation.ledger COMMAND walters_audit_runner --out "${check_dir}")
set_tests_properties(validation.ledger PROPERTIES LABELS validation FIXTURES_REQUIRED audit_records
                                                   FIXTURES_SETUP audit_summary)
# The recall self-test of the reading search (docs/audit-format.md): the runner's search_recall.json.
add_test(NAME validation.search_recall
         COMMAND ${CMAKE_COMMAND} -DFILE=${check_dir}/search_recall.json -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_recall.cmake)
set_tests_properties(validation.search_recall PROPERTIES LABELS validation FIXTURES_REQUIRED audit_summary)

# Coverage of the thesis: equations tagged with \thesiseq, tables and figures regenerated.
add_executable(walters_coverage support/coverage.cpp)
target_link_libraries(walters_coverage PRIVATE walters_audit_support)
target_compile_definitions(walters_coverage PRIVATE WALTERS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
walters_set_warnings(walters_coverage)
walters_set_validation_optimisation(walters_coverage)
add_custom_target(coverage
  COMMAND walters_coverage --out "${WALTERS_AUDIT_DIR}"
  COMMENT "Thesis coverage" VERBATIM USES_TERMINAL)
add_dependencies(coverage walters_coverage audit)

# The runner's verdict rules can fail: one case per rule (validation/rules/README.md).
foreach(case_expect IN ITEMS ok:pass r4-marked:pass r1:R1 r2:R2 r3:R3 r4:R4 r5:R5 r6:R6 r7:R7)
  string(REPLACE ":" ";" pair "${case_expect}")
  list(GET pair 0 case)
  list(GET pair 1 expect)
  add_test(NAME validation.rules.${case}
           COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:walters_audit_runner>
                   -DCASE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/rules/${case} -DCOMMON=${CMAKE_CURRENT_SOURCE_DIR}/rules/common
                   -DWORK=${PROJECT_BINARY_DIR}/rules-test/${case} -DEXPECT=${expect}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/rules/run_case.cmake)
  set_tests_properties(validation.rules.${case} PROPERTIES LABELS validation)
endforeach()

walters_single_threaded_blas_tests()

# Maintainer check: every quote span of validation/claims.tsv and validation/conclusions.tsv
# against the thesis text, when ../shared/thesis/walters-1993.md is beside the checkout (a
# user's clone does not hold the thesis: the test then reports itself skipped, saying why).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_FOUND)
  add_test(NAME validation.quote_spans
           COMMAND Python3::Interpreter "${PROJECT_SOURCE_DIR}/scripts/thesis-spans" check)
  set_tests_properties(validation.quote_spans PROPERTIES LABELS validation SKIP_RETURN_CODE 77)
endif()
