# Compiles SOURCE with COMPILER and the default flags; passes when the build fails with
# core/eigen.hpp's message (the clash is refused at compile time instead of aborting at run time).
execute_process(COMMAND ${COMPILER} -O2 -std=c++20 -fsyntax-only -I${ROOT} -isystem ${EIGEN} ${SOURCE}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled: Eigen configured differently from the library was not refused")
endif()
if(NOT "${out}${err}" MATCHES "Eigen was configured differently from the library")
  message(FATAL_ERROR "${SOURCE} failed for another reason:\n${out}${err}")
endif()
message(STATUS "refused as expected")
