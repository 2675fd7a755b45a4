# One Blender check: exports a transition with `inbetween export` (BVH + CSV of our FK), then has
# Blender import the BVH with its own importer and compare every bone head per frame.
#   cmake -DINBETWEEN=<exe> -DCLIP=<bvh> -DSTART=<n> -DOUT=<prefix> -DLIMIT=<file units>
#         [-DSPLICE=ON] -DSCRIPT=<compare_import.py> -P blender_check.cmake
# Without Blender it prints BLENDER-SKIPPED (ctest shows the test as skipped), and fails under CI=true.
find_program(BLENDER blender)
if(NOT BLENDER)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "CI=true but blender is not installed (Debian package blender)")
  endif()
  message("BLENDER-SKIPPED: blender not found (apt-get install blender)")
  return()
endif()
set(splice "")
if(SPLICE)
  set(splice --splice)
endif()
execute_process(COMMAND ${INBETWEEN} export --clip ${CLIP} --start ${START} ${splice} --out ${OUT}.bvh --csv ${OUT}.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "inbetween export failed (${rc}):\n${out}${err}")
endif()
message("${out}")
execute_process(COMMAND ${BLENDER} -b --factory-startup --python ${SCRIPT} -- ${OUT}.bvh ${OUT}.csv ${LIMIT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "blender check:[^\n]*" line "${out}${err}")
message("${line}")
if(NOT rc EQUAL 0 OR line STREQUAL "")
  message(FATAL_ERROR "Blender's import differs from our reader (or failed):\n${out}${err}")
endif()
