# Runs one CLI invocation and checks its exit code and output:
#   cmake -DCMD="prog;arg;..." -DEXIT=<code|nonzero> -DMATCH=<regex> [-DWORKDIR=dir]
#         [-DNEEDS="path;..."] -P expect.cmake
# A NEEDS path (real data) that is missing skips the test ("SKIPPED:", ctest's
# SKIP_REGULAR_EXPRESSION), except under CI=true, where it fails.
foreach(path ${NEEDS})
  if(NOT EXISTS "${path}")
    if("$ENV{CI}" STREQUAL "true")
      message(FATAL_ERROR "CI=true but the real data is missing: ${path}")
    endif()
    message(STATUS "SKIPPED: real data missing: ${path}")
    return()
  endif()
endforeach()
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                WORKING_DIRECTORY ${WORKDIR})
set(all "${out}${err}")
if(EXIT STREQUAL "nonzero")
  if(rc EQUAL 0)
    message(FATAL_ERROR "expected a non-zero exit, got 0\n${all}")
  endif()
elseif(NOT rc EQUAL EXIT)
  message(FATAL_ERROR "expected exit ${EXIT}, got ${rc}\n${all}")
endif()
if(DEFINED MATCH AND NOT all MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match '${MATCH}':\n${all}")
endif()
