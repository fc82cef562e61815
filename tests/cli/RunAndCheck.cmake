# Runs COMMAND (a ;-list), then checks its exit status equals EXPECT_STATUS and that its
# combined output matches EXPECT_REGEX. Used for the keelson-batch command-line tests.
# With CLEAN, that folder is removed first (a command that refuses to write into one).
if(CLEAN)
  file(REMOVE_RECURSE "${CLEAN}")
endif()
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err WORKING_DIRECTORY "${WORKDIR}")
set(all "${out}${err}")
if(NOT status STREQUAL "${EXPECT_STATUS}")
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECT_STATUS}; output:\n${all}")
endif()
if(EXPECT_REGEX AND NOT all MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match '${EXPECT_REGEX}':\n${all}")
endif()
message(STATUS "exit ${status} as expected; output:\n${all}")
