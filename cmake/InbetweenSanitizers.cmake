# Sanitizer builds (the `asan` and `tsan` presets). A sanitizer must see every translation unit
# of a program, third-party sources included, so these are the project's only directory-wide
# flags. INBETWEEN_SANITIZE: "" (none), "address" (AddressSanitizer + UndefinedBehaviorSanitizer,
# first report aborts) or "thread" (ThreadSanitizer).
set(INBETWEEN_SANITIZE "" CACHE STRING "Sanitizer build: empty, address (ASan+UBSan) or thread (TSan)")
set_property(CACHE INBETWEEN_SANITIZE PROPERTY STRINGS "" address thread)

set(INBETWEEN_SANITIZER_FLAGS "")
if(INBETWEEN_SANITIZE STREQUAL "address")
  set(INBETWEEN_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
elseif(INBETWEEN_SANITIZE STREQUAL "thread")
  set(INBETWEEN_SANITIZER_FLAGS -fsanitize=thread -fno-omit-frame-pointer)
elseif(NOT INBETWEEN_SANITIZE STREQUAL "")
  message(FATAL_ERROR "INBETWEEN_SANITIZE='${INBETWEEN_SANITIZE}': expected empty, address or thread")
endif()
# libFuzzer builds (the `fuzz` preset): coverage instrumentation and ASan+UBSan everywhere; the
# harnesses themselves link -fsanitize=fuzzer (tests/fuzz).
if(INBETWEEN_FUZZ)
  if(INBETWEEN_SANITIZER_FLAGS)
    message(FATAL_ERROR "INBETWEEN_FUZZ brings its own sanitizers: leave INBETWEEN_SANITIZE empty")
  endif()
  set(INBETWEEN_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(INBETWEEN_SANITIZER_FLAGS)
  add_compile_options(${INBETWEEN_SANITIZER_FLAGS})
  add_link_options(${INBETWEEN_SANITIZER_FLAGS})
  if(INBETWEEN_NATIVE)
    message(FATAL_ERROR "INBETWEEN_SANITIZE needs INBETWEEN_NATIVE=OFF (the sanitizer presets set it)")
  endif()
endif()
