// Must NOT compile: Eigen included before the core's headers, with its own default settings
// (glibc malloc at 16 bytes, or the ISA's alignment under -mavx), which would not match the
// library's allocator. tests/abi checks that core/eigen.hpp stops the build with its #error.
#include <Eigen/Core>

#include "core/motion/skeleton.hpp"

int main() { return 0; }
