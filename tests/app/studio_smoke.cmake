# The studio smoke test: runs the real inbetween-studio under Xvfb with a temporary HOME/XDG
# folder, loading a model and a clip, keys at --start, until the result is drawn; saves a
# screenshot and checks it holds five non-empty panes (3 + 2) and the error plot.
# Without the data clip it fails under CI=true and prints "SKIPPED:" otherwise, which ctest's
# SKIP_REGULAR_EXPRESSION reports as skipped (not passed).
if(NOT EXISTS ${CLIP})
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "data clip ${CLIP} missing (CI=true)")
  endif()
  message(STATUS "SKIPPED: data clip ${CLIP} missing")
  return()
endif()
# Under the asan preset: the window system's GL driver (Mesa's DRI driver, dlopen'ed by GLX and
# closed at exit) leaves allocations that LeakSanitizer cannot attribute to any module; the
# studio is still checked for every memory error, its leaks by the unit tests of its state.
if(DEFINED ENV{ASAN_OPTIONS})
  set(ENV{ASAN_OPTIONS} "$ENV{ASAN_OPTIONS}:detect_leaks=0")
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/home ${WORK}/config)
set(ENV{HOME} ${WORK}/home)
set(ENV{XDG_CONFIG_HOME} ${WORK}/config)
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24"
          ${STUDIO} --model ${MODEL} --clip ${CLIP} --start 200 --screenshot ${WORK}/studio.png --exit-after-frames 8
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 150)
message(STATUS "studio: rc=${rc}\n${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "inbetween-studio exited with ${rc}")
endif()
execute_process(COMMAND ${CHECK} ${WORK}/studio.png ${WORK}/studio.png.layout.json RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the screenshot check failed")
endif()
