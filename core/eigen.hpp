// Eigen as every translation unit that uses the core must see it: the core's headers include
// Eigen through this file. What Eigen derives from the compiler's ISA flags and what crosses the
// library boundary is fixed here (and as PUBLIC compile definitions of inbetween::core), the same
// for the library (its kernel files built for AVX2 / AVX-512, -march=native in the native preset)
// and for a program built with plain `g++ -O2`:
//   EIGEN_MALLOC_ALREADY_ALIGNED 0   every heap block through Eigen's own aligned malloc, which
//                                    frees a block whatever alignment it was made with (by
//                                    default code built without -mavx uses glibc's malloc and
//                                    code built with it Eigen's: mixed, they abort, "double free");
//   EIGEN_MAX_ALIGN_BYTES 64         every heap block 64-byte aligned (AVX-512's need), so code of
//                                    any ISA may rely on the alignment its packets want;
//   EIGEN_MAX_STATIC_ALIGN_BYTES 16  the layout of fixed-size members: the x86-64 baseline's.
// A program that includes a core header before Eigen agrees; one that included Eigen first with
// other settings stops here with an #error.
#pragma once

#if !defined(EIGEN_WORLD_VERSION)  // Eigen not yet included in this translation unit
#ifndef EIGEN_MALLOC_ALREADY_ALIGNED
#define EIGEN_MALLOC_ALREADY_ALIGNED 0
#endif
#ifndef EIGEN_MAX_ALIGN_BYTES
#define EIGEN_MAX_ALIGN_BYTES 64
#endif
#ifndef EIGEN_MAX_STATIC_ALIGN_BYTES
#define EIGEN_MAX_STATIC_ALIGN_BYTES 16
#endif
#endif

#include <Eigen/Core>

#if EIGEN_MALLOC_ALREADY_ALIGNED != 0 || EIGEN_MAX_ALIGN_BYTES != 64 || EIGEN_MAX_STATIC_ALIGN_BYTES != 16
#error "inbetween core: Eigen was configured differently from the library (include core headers before Eigen, or define EIGEN_MALLOC_ALREADY_ALIGNED=0 EIGEN_MAX_ALIGN_BYTES=64 EIGEN_MAX_STATIC_ALIGN_BYTES=16; CMake's inbetween::core target does)"
#endif
