# A real client reads our exports: Blender's own BVH importer, headless, bone heads per frame
# against our FK (≤ 0.5 cm, given in each file's units). Label `blender`.
set(zoo ${INBETWEEN_DATA_DIR}/../bvh-zoo)
set(out_dir ${PROJECT_BINARY_DIR}/test-scratch/blender)
file(MAKE_DIRECTORY ${out_dir})
# inbetween_blender_test(<name> <clip> <start> <limit in file units> [SPLICE])
function(inbetween_blender_test name clip start limit)
  set(splice OFF)
  if(ARGN STREQUAL "SPLICE")
    set(splice ON)
  endif()
  add_test(NAME blender.${name}
           COMMAND ${CMAKE_COMMAND} -DINBETWEEN=$<TARGET_FILE:inbetween> -DCLIP=${clip} -DSTART=${start}
                   -DOUT=${out_dir}/${name} -DLIMIT=${limit} -DSPLICE=${splice}
                   -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/compare_import.py -P ${CMAKE_CURRENT_SOURCE_DIR}/blender_check.cmake)
  set_tests_properties(blender.${name} PROPERTIES LABELS blender SKIP_REGULAR_EXPRESSION "BLENDER-SKIPPED" TIMEOUT 120)
endfunction()

inbetween_blender_test(acLSTM_martial ${INBETWEEN_DATA_DIR}/martial/03.bvh 1200 0.5)
inbetween_blender_test(rokoko_cm_splice ${zoo}/rokoko_dance_100fps.bvh 400 0.5 SPLICE)
inbetween_blender_test(second_life_6_channels_splice ${zoo}/sl_poser_walk_noindent.bvh 5 0.5 SPLICE)
inbetween_blender_test(pymo_inches ${zoo}/pymo_walk_120fps.bvh 300 0.19685)
inbetween_blender_test(video2bvh_zup_mm ${zoo}/video2bvh_zup_mm.bvh 300 5.0)
