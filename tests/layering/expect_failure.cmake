# Runs a layering check on a fixture and passes only when the check fails with the expected message:
# the proof that the check catches that fault.
# Run: cmake -DSCRIPT=<check.cmake> "-DARGS=<-D arguments;...>" -DEXPECT=<regex> -P expect_failure.cmake
cmake_minimum_required(VERSION 3.20)
execute_process(COMMAND ${CMAKE_COMMAND} ${ARGS} -P ${SCRIPT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "the check passed on a fixture with a fault; expected a failure matching: ${EXPECT}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "the check failed, but without the expected message: ${EXPECT}")
endif()
message(STATUS "caught, as expected: ${EXPECT}")
