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

# ctest torch_train.{parity,ddp,resume,cxx} (label "torch"): tools/torch_train.py on a small export
# of the martial clips (width 16, lengths 5–12): (parity) the C++ runtime (artn_export_predict)
# reproduces a torch-trained model's validation predictions within 1e-4 normalized units; (ddp) two
# gloo processes with a global batch of 32 end with the weights of one process with 32; (resume) a
# run stopped after 3 steps and resumed equals an uninterrupted one bit for bit; (cxx) one epoch of
# torch_train.py ends with the weights of one epoch of `inbetween train` up to float rounding. Each
# skips (exit 77) without torch or the data, except under CI=true, where it fails.
foreach(check parity ddp resume cxx)
  if(EXISTS ${INBETWEEN_TORCH_PYTHON})
    add_test(NAME torch_train.${check}
             COMMAND ${INBETWEEN_TORCH_PYTHON} ${INBETWEEN_TOOLS_DIR}/torch_train.py selftest ${check}
                     --inbetween $<TARGET_FILE:inbetween> --predict $<TARGET_FILE:artn_export_predict>
                     --data ${INBETWEEN_DATA_DIR} --workdir ${CMAKE_CURRENT_BINARY_DIR}/torch-train-${check})
  else()
    add_test(NAME torch_train.${check}
             COMMAND sh -c "echo '${INBETWEEN_TORCH_PYTHON} not found'; [ \"$CI\" != true ] && exit 77; exit 1")
  endif()
  set_tests_properties(torch_train.${check} PROPERTIES LABELS torch SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
