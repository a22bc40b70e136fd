# Runs walters_audit_runner on one rule-test case and checks its verdict (see README.md).
# -DRUNNER= -DCASE_DIR= -DCOMMON= -DWORK= -DEXPECT=pass|R1..R7
file(REMOVE_RECURSE "${WORK}")
file(COPY "${CASE_DIR}/" DESTINATION "${WORK}")
execute_process(COMMAND "${RUNNER}" --ledger "${COMMON}/ledger" --out "${WORK}" --errata "${COMMON}/errata.md"
                        --items "${COMMON}/items.tsv" --errata-kinds "${WORK}/errata.tsv"
                        --conclusions "${COMMON}/conclusions.tsv"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(EXPECT STREQUAL "pass")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "runner should pass, exit ${rc}:\n${err}")
  endif()
  if(NOT EXISTS "${WORK}/errata.json")
    message(FATAL_ERROR "runner wrote no errata.json")
  endif()
  file(READ "${WORK}/conclusions.json" conclusions)
  # C1 rests on the claim K4 (holds) and the value K2: its claim decides, holds both ways. C2 rests
  # on the value K2 only, which an erratum explains: fails as printed, holds corrected.
  foreach(check IN ITEMS "0;ON;ON" "1;OFF;ON")
    list(GET check 0 index)
    list(GET check 1 want_printed)
    list(GET check 2 want_corrected)
    string(JSON as_printed GET "${conclusions}" ${index} holds_as_printed)
    string(JSON corrected GET "${conclusions}" ${index} holds_corrected)
    if(NOT as_printed STREQUAL want_printed OR NOT corrected STREQUAL want_corrected)
      message(FATAL_ERROR "conclusion ${index}: holds_as_printed ${as_printed}, holds_corrected ${corrected}; "
                          "expected ${want_printed}, ${want_corrected}")
    endif()
  endforeach()
else()
  string(FIND "${err}" "FAIL ${EXPECT} " at)
  if(NOT rc EQUAL 1 OR at EQUAL -1)
    message(FATAL_ERROR "runner should fail with rule ${EXPECT}, exit ${rc}:\n${err}")
  endif()
endif()
