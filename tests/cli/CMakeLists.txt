# Command-line behaviour: exit codes and messages that name the flag or file.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
set(scratch ${PROJECT_BINARY_DIR}/test-scratch/cli)
file(MAKE_DIRECTORY ${scratch})
file(WRITE ${scratch}/broken.bvh "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n}\nMOTION\nFrames: 2\nFrame Time: 0.01\n0 0 0 0 0 0\n1 2\n")

# inbetween_cli_test(<name> <exit|nonzero> <regex> <args...>)
function(inbetween_cli_test name exit match)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:inbetween>;${ARGN}" -DEXIT=${exit} "-DMATCH=${match}"
                   -DWORKDIR=${scratch} -P ${expect})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

inbetween_cli_test(help 0 "commands:" --help)
inbetween_cli_test(no_command 2 "usage:")
inbetween_cli_test(unknown_command 2 "unknown command 'frobnicate'" frobnicate)
inbetween_cli_test(dataset_help 0 "Table 1" dataset --help)
inbetween_cli_test(bad_frames_value nonzero "--frames: 'abc' is not a whole number" dataset --frames abc x)
inbetween_cli_test(frames_out_of_range nonzero "--frames: 2 is out of range" dataset --frames 2 x)
inbetween_cli_test(unknown_flag nonzero "unknown flag --bogus" baseline --bogus x)
inbetween_cli_test(missing_value nonzero "flag --split needs a value" dataset x --split)
inbetween_cli_test(bad_split nonzero "--split: 'half' is not one of window, file" dataset --split half x)
inbetween_cli_test(missing_input nonzero "no such file or folder" dataset /nonexistent/folder)
inbetween_cli_test(no_input nonzero "no input" baseline)
inbetween_cli_test(broken_bvh_names_line nonzero "broken.bvh:11" dataset broken.bvh)
inbetween_cli_test(train_needs_out nonzero "--out MODEL.safetensors is required" train x)
inbetween_cli_test(generate_bad_model nonzero "nope.safetensors" generate --model nope.safetensors --clip x.bvh)
inbetween_cli_test(generate_bad_method nonzero "--method: 'best' is not one of" generate --model m --clip c --method best)
inbetween_cli_test(demo_synthetic 0 "synthetic \\(built-in\\)" demo --synthetic)

# convert: flag errors, an exact f32 rewrite, and the fp16 drift check on real windows (the shipped
# martial-30 model drifts above 1e-3 normalized, so f16 is refused and nothing is written).
set(shipped_m30 ${PROJECT_SOURCE_DIR}/assets/models/martial-30.safetensors)
inbetween_cli_test(convert_bad_dtype nonzero "--dtype: 'f8' is not one of f16, f32" convert --model m --out o --dtype f8)
inbetween_cli_test(convert_needs_out nonzero "--out is required" convert --model m)
inbetween_cli_test(convert_f32 0 "wrote .*m30-f32.safetensors \\(f32 weights"
                   convert --model ${shipped_m30} --out ${scratch}/m30-f32.safetensors --dtype f32)
inbetween_cli_test(convert_f16_drift_check nonzero "fp16 weights \\(file\\): +max \\|d\\| [0-9.e+-]+ normalized.*OUTSIDE 1e-3.*nothing written"
                   convert --model ${shipped_m30} --out ${scratch}/m30-f16.safetensors --stride 120
                   ${INBETWEEN_DATA_DIR}/martial/03.bvh)

# generate: the shipped model is the default; a bad --style names the flag.
inbetween_cli_test(generate_bad_style nonzero "--style: 'salsa' is not one of martial, indian" generate --style salsa --clip x.bvh)
inbetween_cli_test(generate_shipped_default 0 "^frame,hip_x,hip_y,hip_z,.*\n30,"
                   generate --clip ${INBETWEEN_DATA_DIR}/martial/03.bvh --start 100 --method artnplus)

# eval and select read the model's own split (window for the shipped models) unless --split says
# otherwise (Table 1: martial f = 30 has 101 window-split and 142 file-split test windows).
inbetween_cli_test(eval_model_split 0 "101 test animations \\(window split\\)"
                   eval --model ${shipped_m30} ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(eval_file_split_model 0 "142 test animations \\(file split\\)"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/file-split/martial-30.safetensors
                   ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(eval_split_override 0 "142 test animations \\(file split\\)"
                   eval --model ${shipped_m30} ${INBETWEEN_DATA_DIR}/martial --split file)
inbetween_cli_test(select_refuses_frames nonzero "--frames: f comes from the model"
                   select --model ${shipped_m30} --frames 60 ${INBETWEEN_DATA_DIR}/martial)
