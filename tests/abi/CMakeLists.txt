# The ABI tests. abi.consumer_default_flags: tests/abi/consumer.cpp compiled OUTSIDE the
# project's target flags, exactly as a user would (`<c++> -O2 -std=c++20 -fopenmp`, no -march,
# none of inbetween_core's compile definitions), linked against libinbetween_core.a as built here
# (-march=native in the native preset; release is baseline with AVX2/AVX-512 kernel files); it reads a real clip, loads a shipped model and generates a
# transition. Sanitizer builds add only their sanitizer flags. abi.eigen_first_is_refused: a
# program that includes Eigen before the core's headers does not compile (core/eigen.hpp).
set(ABI_CONSUMER ${CMAKE_CURRENT_BINARY_DIR}/abi_consumer)
set(ABI_FLAGS -O2 -std=c++20 -fopenmp ${INBETWEEN_SANITIZER_FLAGS})
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(ABI_INCLUDES -I${PROJECT_SOURCE_DIR})
foreach(dir ${_eigen_includes})
  list(APPEND ABI_INCLUDES -isystem ${dir})
endforeach()
add_custom_command(
  OUTPUT ${ABI_CONSUMER}
  COMMAND ${CMAKE_CXX_COMPILER} ${ABI_FLAGS} ${ABI_INCLUDES} ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cpp
          $<TARGET_FILE:inbetween_core> -o ${ABI_CONSUMER}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cpp inbetween_core
  COMMENT "Building the ABI consumer with default flags (${CMAKE_CXX_COMPILER} -O2, no -march)"
  VERBATIM)
add_custom_target(abi_consumer ALL DEPENDS ${ABI_CONSUMER})
add_test(NAME abi.consumer_default_flags
         COMMAND ${ABI_CONSUMER} ${INBETWEEN_DATA_DIR}/martial/03.bvh
                 ${PROJECT_SOURCE_DIR}/assets/models/martial-30.safetensors)
set_tests_properties(abi.consumer_default_flags PROPERTIES LABELS abi SKIP_RETURN_CODE 77 TIMEOUT 300)

list(GET _eigen_includes 0 _eigen_dir)
add_test(NAME abi.eigen_first_is_refused
         COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DROOT=${PROJECT_SOURCE_DIR} -DEIGEN=${_eigen_dir}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/eigen_first.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_refused.cmake)
set_tests_properties(abi.eigen_first_is_refused PROPERTIES LABELS abi TIMEOUT 120)
