# Runs Doxygen and, when it fails or warns, prints its warnings log (WARN_LOGFILE keeps the
# warnings out of the console, and a CI log would otherwise show only "subcommand failed").
#   cmake -DDOXYGEN=<exe> -DDOXYFILE=<file> -DLOG=<warnings log> -P RunDoxygen.cmake
execute_process(COMMAND "${DOXYGEN}" "${DOXYFILE}" RESULT_VARIABLE status)
if(EXISTS "${LOG}")
  file(READ "${LOG}" warnings)
  if(NOT warnings STREQUAL "")
    message("doxygen warnings (${LOG}):\n${warnings}")
  endif()
endif()
if(NOT status EQUAL 0)
  message(FATAL_ERROR "doxygen failed (status ${status}); warnings are errors in this build")
endif()
