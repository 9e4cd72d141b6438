# Runs a command and checks its exit code and output.
#   cmake -DCOMMAND="prog;arg;..." -DEXPECT_CODE=N [-DEXPECT_OUTPUT=regex] -P expect_cli.cmake
# EXPECT_OUTPUT is matched against standard output and standard error together.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT code STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}\n--- output ---\n${all}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT all MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "output does not match '${EXPECT_OUTPUT}'\n--- output ---\n${all}")
endif()
