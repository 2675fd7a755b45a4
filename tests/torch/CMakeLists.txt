# ctest torch_parity (label "torch"): core/nn's ARTN against the PyTorch reference. Runs
# `artn_torch.py check`, which calls artn_parity_dump for a small and the paper shape in double
# and float, compares loss, predictions and every gradient, and checks that two corrupted
# fixtures are rejected. Without torch it skips (exit 77), except under CI=true, where it fails.
set(INBETWEEN_TORCH_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python that can import torch, for tools/artn_torch.py (Debian python3-torch)")
get_filename_component(INBETWEEN_TOOLS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../tools ABSOLUTE)

if(EXISTS ${INBETWEEN_TORCH_PYTHON})
  add_test(NAME torch_parity
           COMMAND ${INBETWEEN_TORCH_PYTHON} ${INBETWEEN_TOOLS_DIR}/artn_torch.py check
                   --dump $<TARGET_FILE:artn_parity_dump>
                   --workdir ${CMAKE_CURRENT_BINARY_DIR}/parity)
else()
  # No interpreter at all: the same skip-or-fail rule as a missing torch module.
  add_test(NAME torch_parity
           COMMAND sh -c "echo '${INBETWEEN_TORCH_PYTHON} not found'; [ \"$CI\" != true ] && exit 77; exit 1")
endif()
set_tests_properties(torch_parity PROPERTIES LABELS torch SKIP_RETURN_CODE 77 TIMEOUT 900)
