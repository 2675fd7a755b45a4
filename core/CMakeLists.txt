# inbetween::core — motion data, kinematics, datasets, features, ARTN. Eigen + std only.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(inbetween_core STATIC ${CORE_SOURCES})
add_library(inbetween::core ALIAS inbetween_core)
target_include_directories(inbetween_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(inbetween_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_compile_definitions(inbetween_core PUBLIC INBETWEEN_VERSION="${PROJECT_VERSION}")
inbetween_target_defaults(inbetween_core)
