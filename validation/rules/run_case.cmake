# Runs walters_audit_runner on one rule-test case and checks its verdict (see README.md).
# -DRUNNER= -DCASE_DIR= -DCOMMON= -DWORK= -DEXPECT=pass|R1..R5
file(REMOVE_RECURSE "${WORK}")
file(COPY "${CASE_DIR}/" DESTINATION "${WORK}")
execute_process(COMMAND "${RUNNER}" --ledger "${COMMON}/ledger" --out "${WORK}" --errata "${COMMON}/errata.md"
                        --items "${COMMON}/items.tsv" --errata-kinds "${WORK}/errata.tsv"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(EXPECT STREQUAL "pass")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "runner should pass, exit ${rc}:\n${err}")
  endif()
  if(NOT EXISTS "${WORK}/errata.json")
    message(FATAL_ERROR "runner wrote no errata.json")
  endif()
else()
  string(FIND "${err}" "FAIL ${EXPECT} " at)
  if(NOT rc EQUAL 1 OR at EQUAL -1)
    message(FATAL_ERROR "runner should fail with rule ${EXPECT}, exit ${rc}:\n${err}")
  endif()
endif()
