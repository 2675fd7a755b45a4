# inbetween::core — motion data, kinematics, datasets, features, ARTN. Eigen + std only.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# Data assets the library reads at run time, embedded as string constants.
set(INBETWEEN_ALIASES_JSON ${PROJECT_SOURCE_DIR}/assets/profiles/cmu-aclstm-22.aliases.json)
set(EMBEDDED_ALIASES_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_aliases.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_ALIASES_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${INBETWEEN_ALIASES_JSON} -DOUT=${EMBEDDED_ALIASES_CPP}
          -DSYMBOL=kCmuAclstm22AliasesJson -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${INBETWEEN_ALIASES_JSON} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding assets/profiles/cmu-aclstm-22.aliases.json"
  VERBATIM)

add_library(inbetween_core STATIC ${CORE_SOURCES} ${EMBEDDED_ALIASES_CPP})
add_library(inbetween::core ALIAS inbetween_core)
target_include_directories(inbetween_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(inbetween_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_definitions(inbetween_core PUBLIC INBETWEEN_VERSION="${PROJECT_VERSION}")
# ABI: what Eigen decides from the compiler's ISA flags and what crosses the library boundary
# (its heap allocator and the alignment of fixed-size members) is pinned to one setting for the
# library and everything that links it, whatever -march each is built with; core/eigen.hpp sets
# the same for a program built without these definitions and refuses a clashing one. Kernels that
# want a given alignment whatever Eigen's settings allocate their own (core/nn/packed_gemm.hpp).
target_compile_definitions(inbetween_core PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=0 EIGEN_MAX_ALIGN_BYTES=64
                                                 EIGEN_MAX_STATIC_ALIGN_BYTES=16)
inbetween_target_defaults(inbetween_core)
