# Sanitizer builds (the `asan` and `tsan` presets). A sanitizer must see every translation unit
# of a program, third-party sources included, so these are the project's only directory-wide
# flags. INBETWEEN_SANITIZE: "" (none), "address" (AddressSanitizer + UndefinedBehaviorSanitizer,
# first report aborts) or "thread" (ThreadSanitizer).
set(INBETWEEN_SANITIZE "" CACHE STRING "Sanitizer build: empty, address (ASan+UBSan) or thread (TSan)")
set_property(CACHE INBETWEEN_SANITIZE PROPERTY STRINGS "" address thread)

set(INBETWEEN_SANITIZER_FLAGS "")
# libFuzzer coverage (INBETWEEN_FUZZ, clang only; on in the `asan` preset): every translation unit
# is also compiled with -fsanitize=fuzzer-no-link, so one ASan + UBSan tree builds both the test
# suite and the fuzz harnesses and compiles the core once for the two. Only the harnesses link
# libFuzzer (-fsanitize=fuzzer, tests/fuzz); the test executables link without it, the ASan
# runtime's coverage callbacks only count. INBETWEEN_FUZZ alone means ASan + UBSan.
if(INBETWEEN_FUZZ)
  if(INBETWEEN_SANITIZE STREQUAL "")
    set(INBETWEEN_SANITIZE address)
  elseif(NOT INBETWEEN_SANITIZE STREQUAL "address")
    message(FATAL_ERROR "INBETWEEN_FUZZ goes with AddressSanitizer: INBETWEEN_SANITIZE must be address or empty")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(INBETWEEN_SANITIZE STREQUAL "address")
  set(INBETWEEN_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
elseif(INBETWEEN_SANITIZE STREQUAL "thread")
  set(INBETWEEN_SANITIZER_FLAGS -fsanitize=thread -fno-omit-frame-pointer)
elseif(NOT INBETWEEN_SANITIZE STREQUAL "")
  message(FATAL_ERROR "INBETWEEN_SANITIZE='${INBETWEEN_SANITIZE}': expected empty, address or thread")
endif()
if(INBETWEEN_SANITIZER_FLAGS)
  add_compile_options(${INBETWEEN_SANITIZER_FLAGS})
  add_link_options(${INBETWEEN_SANITIZER_FLAGS})
  if(INBETWEEN_NATIVE)
    message(FATAL_ERROR "INBETWEEN_SANITIZE needs INBETWEEN_NATIVE=OFF (the sanitizer presets set it)")
  endif()
endif()
