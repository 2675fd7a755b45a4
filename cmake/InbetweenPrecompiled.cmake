# inbetween_precompiled_headers(<target>): Eigen and the standard headers that most of the
# project's files include, precompiled once per target instead of parsed in each of its files
# (about 3 CPU seconds a file; for targets of several files). PRIVATE: nothing of it reaches a
# program that links the target. Eigen comes in through core/eigen.hpp, so it is configured by
# the core's ABI rule (README "ABI") as in every file. The tests share one precompiled header of
# their own (tests/CMakeLists.txt).
function(inbetween_precompiled_headers target)
  target_precompile_headers(${target} PRIVATE
    ${PROJECT_SOURCE_DIR}/core/eigen.hpp
    <algorithm> <array> <cmath> <cstdint> <filesystem> <optional> <string> <string_view> <vector>)
endfunction()
