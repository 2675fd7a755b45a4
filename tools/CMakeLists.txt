# tools/: developer programs that are not part of the app. artn_parity_dump writes the fixtures
# that tools/artn_torch.py compares with PyTorch; tests/torch registers that comparison and those
# of tools/torch_train.py.
add_executable(artn_parity_dump artn_parity_dump.cpp)
target_link_libraries(artn_parity_dump PRIVATE inbetween::core)
target_compile_features(artn_parity_dump PRIVATE cxx_std_20)
inbetween_warnings(artn_parity_dump)
inbetween_optimization(artn_parity_dump)

# artn_export_predict: the C++ runtime's predictions on an export's validation sequences, which
# tools/torch_train.py compares with PyTorch's (tests/torch).
add_executable(artn_export_predict artn_export_predict.cpp)
target_link_libraries(artn_export_predict PRIVATE inbetween::core)
target_compile_features(artn_export_predict PRIVATE cxx_std_20)
inbetween_warnings(artn_export_predict)
inbetween_optimization(artn_export_predict)

# Added from here (not from tests/) because the test needs the artn_parity_dump target.
if(INBETWEEN_BUILD_TESTS)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../tests/torch ${CMAKE_BINARY_DIR}/tests/torch)
endif()
