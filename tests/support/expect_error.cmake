# cmake -DCOMMAND="prog;args" -DEXPECT=regex -P expect_error.cmake: passes when the command exits
# with status 1 or 2 (an error it reports, not a crash or a signal) and its output (stdout and
# stderr) matches EXPECT.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(APPEND out "${err}")
if(NOT status MATCHES "^[12]$")
  message(FATAL_ERROR "expected exit status 1 or 2, got '${status}'; output:\n${out}")
endif()
if(NOT out MATCHES "${EXPECT}")
  message(FATAL_ERROR "the output does not match '${EXPECT}':\n${out}")
endif()
