# inbetween::core — motion data, kinematics, datasets, features, ARTN. Eigen + std only.
# Folders: motion/ (skeletons, BVH, FK, rigs), io/ (files), data/ (datasets, features, metrics,
# evaluation), nn/ (the network), train/ (the trainer); the methods at the top (README.md).
set(CORE_SOURCES
    artn_plus.cpp
    clip_export.cpp
    clip_keys.cpp
    clip_transition.cpp
    key_velocity.cpp
    data/any_rig_clips.cpp
    data/dataset.cpp
    data/evaluation.cpp
    data/features.cpp
    data/field_metrics.cpp
    data/half_precision.cpp
    data/metrics.cpp
    data/motion_quality.cpp
    data/network_inputs.cpp
    data/recipe.cpp
    hermite.cpp
    inter.cpp
    method.cpp
    io/json.cpp
    io/model_file.cpp
    io/safetensors.cpp
    io/text_file.cpp
    motion/body_frame.cpp
    motion/bvh.cpp
    motion/foot_cleanup.cpp
    motion/kinematics.cpp
    motion/motion_clip.cpp
    motion/profile.cpp
    motion/retarget.cpp
    motion/rig_clip.cpp
    motion/rig_mapping.cpp
    motion/rig_names.cpp
    motion/rig_plausibility.cpp
    motion/rig_space.cpp
    motion/rig_structure.cpp
    motion/sides.cpp
    motion/synthetic.cpp
    nn/artn.cpp
    nn/artn_params.cpp
    nn/batch.cpp
    nn/cpu_features.cpp
    nn/init.cpp
    nn/kernels/portable.cpp
    nn/optimizer.cpp
    nn/packed_gemm.cpp
    nn/param_buffer.cpp
    nn/threads.cpp
    nn/weight_operator.cpp
    train/checkpoint.cpp
    train/sampled_sequences.cpp
    train/export.cpp
    train/sequence_set.cpp
    train/trainer.cpp
    slerp.cpp
    transition.cpp)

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

# The vector kernels of core/nn: each table in its own unit with its own ISA flags, chosen at run
# time from cpuid (core/nn/kernels/kernel_table.hpp); the rest of the library stays baseline.
# No precompiled header for them (it was compiled with the baseline flags).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(X86_KERNEL_SOURCES nn/kernels/avx2.cpp nn/kernels/avx512.cpp)
  list(APPEND CORE_SOURCES ${X86_KERNEL_SOURCES})
  set_source_files_properties(nn/kernels/avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;-mf16c" SKIP_PRECOMPILE_HEADERS ON)
  set_source_files_properties(nn/kernels/avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-mfma;-mf16c" SKIP_PRECOMPILE_HEADERS ON)
endif()

# Adam's update takes sqrt of v ≥ 0 only: without errno the loop is vectorized (sqrtps), with the
# same correctly rounded results. Its own flags, so no precompiled header.
set_source_files_properties(nn/optimizer.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno" SKIP_PRECOMPILE_HEADERS ON)

add_library(inbetween_core STATIC ${CORE_SOURCES} ${EMBEDDED_ALIASES_CPP})
if(X86_KERNEL_SOURCES)
  target_compile_definitions(inbetween_core PRIVATE INBETWEEN_X86_KERNELS=1)
endif()
add_library(inbetween::core ALIAS inbetween_core)
target_include_directories(inbetween_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(inbetween_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_features(inbetween_core PUBLIC cxx_std_20)
target_compile_definitions(inbetween_core PUBLIC INBETWEEN_VERSION="${PROJECT_VERSION}")
# ABI: what Eigen decides from the compiler's ISA flags and what crosses the library boundary
# (its heap allocator and the alignment of fixed-size members) is pinned to one setting for the
# library and everything that links it, whatever -march each is built with; core/eigen.hpp sets
# the same for a program built without these definitions and refuses a clashing one. Kernels that
# want a given alignment whatever Eigen's settings allocate their own (core/nn/packed_gemm.hpp).
target_compile_definitions(inbetween_core PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=0 EIGEN_MAX_ALIGN_BYTES=64
                                                 EIGEN_MAX_STATIC_ALIGN_BYTES=16)
inbetween_warnings(inbetween_core)
inbetween_optimization(inbetween_core)
inbetween_precompiled_headers(inbetween_core)
