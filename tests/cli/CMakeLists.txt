# Command-line behaviour: exit codes and messages that name the flag or file.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
set(scratch ${PROJECT_BINARY_DIR}/test-scratch/cli)
file(MAKE_DIRECTORY ${scratch})
file(WRITE ${scratch}/broken.bvh "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n}\nMOTION\nFrames: 2\nFrame Time: 0.01\n0 0 0 0 0 0\n1 2\n")

# inbetween_cli_test(<name> <exit|nonzero> <regex> <args...>). Arguments under the real data's
# folder (../shared/data) are checked first by expect.cmake: missing, the test is skipped
# (fails under CI=true).
get_filename_component(data_root ${INBETWEEN_DATA_DIR} DIRECTORY)
function(inbetween_cli_test name exit match)
  set(needs "")
  foreach(arg ${ARGN})
    string(FIND "${arg}" "${data_root}/" at)
    if(at EQUAL 0)
      list(APPEND needs ${arg})
    endif()
  endforeach()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:inbetween>;${ARGN}" -DEXIT=${exit} "-DMATCH=${match}"
                   "-DNEEDS=${needs}" -DWORKDIR=${scratch} -P ${expect})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli SKIP_REGULAR_EXPRESSION "SKIPPED: ")
endfunction()

inbetween_cli_test(help 0 "commands:" --help)
inbetween_cli_test(no_command 2 "usage:")
inbetween_cli_test(unknown_command 2 "unknown command 'frobnicate'" frobnicate)
inbetween_cli_test(dataset_help 0 "Table 1" dataset --help)
# A wrong flag exits 2 (a usage error) naming the flag; a file or data error exits 1.
inbetween_cli_test(bad_frames_value 2 "--frames: 'abc' is not a whole number" dataset --frames abc x)
inbetween_cli_test(frames_out_of_range 2 "--frames: 2 is out of range \\[3, 100000\\]" dataset --frames 2 x)
inbetween_cli_test(unknown_flag 2 "unknown flag --bogus" baseline --bogus x)
inbetween_cli_test(missing_value 2 "flag --split needs a value" dataset x --split)
inbetween_cli_test(bad_split 2 "--split: 'half' is not one of window, file" dataset --split half x)
inbetween_cli_test(switch_with_value 2 "flag --json takes no value" dataset --json=yes x)
inbetween_cli_test(stray_argument 2 "unexpected argument 'stray'" export stray --clip c.bvh --out o.bvh)
inbetween_cli_test(baseline_refuses_split 2 "--split and --seed do not apply" baseline --split file x)
inbetween_cli_test(train_help 0 "--hidden N +LSTM and encoder width \\(default 128; --paper: 512"
                   train --help)
inbetween_cli_test(render_start_beyond_clip 2 "flag --start: 99999 is out of range \\[0, "
                   render --clip ${INBETWEEN_DATA_DIR}/martial/03.bvh --start 99999 --out ${scratch}/never.png)
inbetween_cli_test(missing_input nonzero "no such file or folder" dataset /nonexistent/folder)
inbetween_cli_test(no_input nonzero "no input" baseline)
inbetween_cli_test(broken_bvh_names_line nonzero "broken.bvh:11" dataset broken.bvh)
inbetween_cli_test(train_needs_out nonzero "--out MODEL.safetensors is required" train x)
inbetween_cli_test(generate_bad_model nonzero "nope.safetensors" generate --model nope.safetensors --clip x.bvh)
inbetween_cli_test(generate_bad_method nonzero "--method: 'best' is not one of" generate --model m --clip c --method best)
inbetween_cli_test(demo_synthetic 0 "synthetic \\(built-in\\)" demo --synthetic)

# convert: flag errors, an exact f32 rewrite, and the fp16 drift check on real windows: the
# paper-protocol martial-30 model (H = 512) moves a joint of martial/07.bvh by 0.058 cm with fp16
# weights (stride 60), at or above the 0.05 cm of exact use, so f16 is refused and nothing is written;
# the default martial-30 model (H = 128) moves them by under 0.01 cm, so its f16 file is written.
set(shipped_m30 ${PROJECT_SOURCE_DIR}/assets/models/paper/martial-30.safetensors)
inbetween_cli_test(convert_bad_dtype nonzero "--dtype: 'f8' is not one of f16, f32" convert --model m --out o --dtype f8)
inbetween_cli_test(convert_needs_out nonzero "--out is required" convert --model m)
inbetween_cli_test(convert_f32 0 "wrote .*m30-f32.safetensors \\(f32 weights"
                   convert --model ${shipped_m30} --out ${scratch}/m30-f32.safetensors --dtype f32)
inbetween_cli_test(convert_f16_drift_check nonzero "fp16 weights \\(file\\): +max \\|d\\| [0-9.e+-]+ normalized.*max [0-9.]+ cm.*OUTSIDE 0.05 cm.*bf16 weights.*by 0.05 cm or more; nothing written"
                   convert --model ${shipped_m30} --out ${scratch}/m30-f16.safetensors --stride 60
                   ${INBETWEEN_DATA_DIR}/martial/07.bvh)
inbetween_cli_test(convert_f16_within_tolerance 0 "fp16 weights \\(file\\): +max .* cm over [0-9]+ windows: within 0.05 cm.*wrote .*default-m30-f16.safetensors \\(f16 weights"
                   convert --model ${PROJECT_SOURCE_DIR}/assets/models/martial-30.safetensors
                   --out ${scratch}/default-m30-f16.safetensors --stride 120 ${INBETWEEN_DATA_DIR}/martial/03.bvh)

# generate: the shipped model is the default; a bad --style names the flag.
inbetween_cli_test(generate_bad_style nonzero "--style: 'salsa' is not one of martial, indian" generate --style salsa --clip x.bvh)
inbetween_cli_test(generate_shipped_default 0 "^frame,hip_x,hip_y,hip_z,.*\n30,"
                   generate --clip ${INBETWEEN_DATA_DIR}/martial/03.bvh --start 100 --method artnplus)

# eval and select read the model's own split (window for the shipped models) unless --split says
# otherwise (Table 1: martial f = 30 has 101 window-split and 142 file-split test windows). The
# checks of other flags evaluate every fourth of those windows (--stride 60, 36 or 41 of them), so
# the sanitizer suite does not spend minutes on paper-width evaluations.
inbetween_cli_test(eval_model_split 0 "101 test animations \\(window split\\)"
                   eval --model ${shipped_m30} ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(eval_file_split_model 0 "142 test animations \\(file, test clip 08.bvh split\\)"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/file-split/martial-30.safetensors
                   ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(eval_split_override 0 "36 test animations \\(file, test clip 08.bvh split\\)"
                   eval --model ${shipped_m30} ${INBETWEEN_DATA_DIR}/martial --split file --stride 60)
inbetween_cli_test(select_bad_pin_root nonzero "flag --pin-root: 'yes' is not one of on, off"
                   select --model ${shipped_m30} --pin-root yes ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(train_help_pin_root 0 "--pin-root on\\|off +bend ARTN's root path to end at x_f's root.*default on; --paper: off"
                   train --help)
# select runs Algorithm 1 as training did, at the training stride: the default martial-30 model
# was trained at stride 5, and its validation clip 09.bvh has 2002 frames, so (2002 − 30)/5 + 1 =
# 395 windows (132 at the tables' stride 15). On a copy, since select rewrites the model.
configure_file(${PROJECT_SOURCE_DIR}/assets/models/martial-30.safetensors ${scratch}/select-m30.safetensors COPYONLY)
inbetween_cli_test(select_training_stride 0 "ARTN\\+ index [0-9]+ of f = 30 \\(Algorithm 1 over 395 validation animations"
                   select --model ${scratch}/select-m30.safetensors ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(select_refuses_frames nonzero "--frames: f comes from the model"
                   select --model ${shipped_m30} --frames 60 ${INBETWEEN_DATA_DIR}/martial)

# The generalizing recipe's flags and the three-part split.
inbetween_cli_test(train_bad_loss nonzero "flag --loss: loss \"cm\" is not one of normalized, features, eq1"
                   train x --out ${scratch}/never.safetensors --loss cm)
inbetween_cli_test(train_bad_facing nonzero "flag --facing: 'north' is not one of canonical, given"
                   train x --out ${scratch}/never.safetensors --facing north)
inbetween_cli_test(train_bad_residual nonzero "flag --residual: 'yes' is not one of on, off"
                   train x --out ${scratch}/never.safetensors --residual yes)
inbetween_cli_test(train_bad_rotations 2 "flag --rotations: '2' is not one of 1, 4"
                   train x --out ${scratch}/never.safetensors --rotations 2)
inbetween_cli_test(train_unknown_test_clip nonzero "clip 99.bvh is not among the inputs"
                   train ${INBETWEEN_DATA_DIR}/martial --out ${scratch}/never.safetensors --test-clip 99.bvh)
inbetween_cli_test(train_missing_init_from nonzero "--init-from: .*nothing.safetensors"
                   train ${INBETWEEN_DATA_DIR}/martial/04.bvh ${INBETWEEN_DATA_DIR}/martial/07.bvh
                   ${INBETWEEN_DATA_DIR}/martial/09.bvh --out ${scratch}/never.safetensors
                   --init-from ${scratch}/nothing.safetensors)
inbetween_cli_test(eval_on_bad nonzero "flag --on: 'train' is not one of test, validation"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/file-split/martial-30.safetensors
                   ${INBETWEEN_DATA_DIR}/martial --on train)
inbetween_cli_test(eval_on_validation_needs_a_validation_clip nonzero "has no validation clip"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/file-split/martial-30.safetensors
                   ${INBETWEEN_DATA_DIR}/martial --on validation)
inbetween_cli_test(eval_has_hermite 0 "\\| space \\| INTER \\| SLERP \\| HERMITE \\| ARTN \\| ARTN\\+ \\|"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/file-split/martial-30.safetensors
                   ${INBETWEEN_DATA_DIR}/martial --stride 60)
inbetween_cli_test(eval_named_test_clip 0 "41 test animations \\(file, test clip 05.bvh split\\)"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/file-split/martial-30.safetensors
                   ${INBETWEEN_DATA_DIR}/martial --test-clip 05.bvh --stride 60)
# A fine-tune keeps its start model's non-commercial licence and names its data.
inbetween_cli_test(train_nc_start 0 "licence: CC BY-NC 4.0 \\(test start\\)"
                   train ${INBETWEEN_DATA_DIR}/martial/04.bvh ${INBETWEEN_DATA_DIR}/martial/07.bvh
                   --validation-clip 07.bvh --epochs 1 --hidden 8 --no-select --licence "CC BY-NC 4.0 (test start)"
                   --data "test start clips" --out ${scratch}/nc-start.safetensors)
inbetween_cli_test(train_fine_tune_keeps_licence 0
                   "training data: .*started from the weights of nc-start.safetensors \\(test start clips\\)\nlicence: CC BY-NC 4.0 \\(test start\\) \\(inherited from nc-start.safetensors\\)"
                   train ${INBETWEEN_DATA_DIR}/martial/04.bvh ${INBETWEEN_DATA_DIR}/martial/07.bvh
                   --validation-clip 07.bvh --epochs 1 --hidden 8 --no-select
                   --init-from ${scratch}/nc-start.safetensors --out ${scratch}/nc-fine-tune.safetensors)
set_tests_properties(cli.train_nc_start PROPERTIES FIXTURES_SETUP nc_start)
set_tests_properties(cli.train_fine_tune_keeps_licence PROPERTIES FIXTURES_REQUIRED nc_start)
inbetween_cli_test(train_needs_held_out_windows nonzero "no validation windows"
                   train ${INBETWEEN_DATA_DIR}/martial/04.bvh --out ${scratch}/never.safetensors)

# Any rig: `info` on other exporters' files (facts of ../shared/data/bvh-zoo/SOURCES.md), generate
# and render on their own skeletons, and the rig flags' errors.
set(zoo ${INBETWEEN_DATA_DIR}/../bvh-zoo)
set(shipped_default_m30 ${PROJECT_SOURCE_DIR}/assets/models/martial-30.safetensors)

# Hand-built rigs for `info`'s mapping (written here, no data): Blender's Rigify metarig exported
# without hand bones (arms end in End Sites; the left forearm's End Site at LEFT_WRIST cm), and a
# Second Life upper body of the model's own joint names (hip, abdomen, chest, neck, head only).
function(inbetween_rigify_fixture path left_wrist)
  set(j3 "CHANNELS 3 Zrotation Xrotation Yrotation\n")
  set(arm_r "JOINT shoulder.R\n{\nOFFSET -3 12 0\n${j3}JOINT upper_arm.R\n{\nOFFSET -15 0 0\n${j3}JOINT forearm.R\n{\nOFFSET -28 0 0\n${j3}End Site\n{\nOFFSET -25 0 0\n}\n}\n}\n}\n")
  set(arm_l "JOINT shoulder.L\n{\nOFFSET 3 12 0\n${j3}JOINT upper_arm.L\n{\nOFFSET 15 0 0\n${j3}JOINT forearm.L\n{\nOFFSET 28 0 0\n${j3}End Site\n{\nOFFSET ${left_wrist} 0 0\n}\n}\n}\n}\n")
  set(leaf "End Site\n{\nOFFSET 0 -5 5\n}\n")
  foreach(side R L)
    if(side STREQUAL "R")
      set(x -9)
    else()
      set(x 9)
    endif()
    set(leg_${side} "JOINT pelvis.${side}\n{\nOFFSET ${x} 2 2\n${j3}${leaf}}\nJOINT thigh.${side}\n{\nOFFSET ${x} -6 0\n${j3}JOINT shin.${side}\n{\nOFFSET 0 -42 0\n${j3}JOINT foot.${side}\n{\nOFFSET 0 -40 0\n${j3}End Site\n{\nOFFSET 0 -6 12\n}\n}\n}\n}\n")
  endforeach()
  set(head "JOINT spine.002\n{\nOFFSET 0 14 0\n${j3}JOINT spine.003\n{\nOFFSET 0 10 0\n${j3}End Site\n{\nOFFSET 0 12 0\n}\n}\n}\n")
  set(zeros "")
  foreach(i RANGE 1 17)  # the 17 joints below the root
    string(APPEND zeros " 0 0 0")
  endforeach()
  file(WRITE ${path} "HIERARCHY\nROOT spine\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                     "${leg_R}${leg_L}JOINT spine.001\n{\nOFFSET 0 30 0\n${j3}${head}${arm_r}${arm_l}}\n}\n"
                     "MOTION\nFrames: 1\nFrame Time: 0.0333333\n0 100 0 0 0 0${zeros}\n")
endfunction()
inbetween_rigify_fixture(${scratch}/rigify_no_hands.bvh 25)
inbetween_rigify_fixture(${scratch}/rigify_long_left_forearm.bvh 35)
set(j3 "CHANNELS 3 Zrotation Xrotation Yrotation\n")
file(WRITE ${scratch}/sl_upper_body.bvh
     "HIERARCHY\nROOT hip\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
     "JOINT abdomen\n{\nOFFSET 0 12 0\n${j3}JOINT chest\n{\nOFFSET 0 20 0\n${j3}JOINT neck\n{\nOFFSET 0 22 0\n${j3}"
     "JOINT head\n{\nOFFSET 0 9 0\n${j3}End Site\n{\nOFFSET 0 10 0\n}\n}\n}\n}\n}\n}\n"
     "MOTION\nFrames: 1\nFrame Time: 0.0333333\n0 100 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n")
inbetween_cli_test(info_end_site_hand 0
                   "mapping onto cmu-aclstm-22: usable.*rCollar +<- shoulder.R +\\(alias\\).*rShldr +<- upper_arm.R +\\(alias\\).*rForeArm +<- forearm.R +\\(alias\\).*rHand +<- forearm.R_end +\\(structure\\).*missing: none"
                   info rigify_no_hands.bvh)
inbetween_cli_test(info_left_right_warning 0
                   "mapping onto cmu-aclstm-22: usable.*mapping warning: the left forearm lForeArm → lHand \\(forearm.L → forearm.L_end\\) is 1.40× as long as the right forearm"
                   info rigify_long_left_forearm.bvh)
inbetween_cli_test(render_prints_the_mapping_warning 0
                   "rigify_long_left_forearm.bvh: mapping warning: the left forearm .* is 1.40× as long as the right forearm"
                   render --mode pose --clip rigify_long_left_forearm.bvh --out ${scratch}/rigify-warning.png)
set_tests_properties(cli.render_prints_the_mapping_warning PROPERTIES DEPENDS cli.info_left_right_warning)
inbetween_cli_test(info_partial_rig_maps_what_it_has 0
                   "hip +<- hip +\\(name\\).*chest +<- chest +\\(name\\).*neck +<- neck +\\(name\\).*head +<- head +\\(name\\).*missing: rCollar, rShldr, rForeArm, rHand, lCollar.*lFoot_end\n"
                   info sl_upper_body.bvh)
inbetween_cli_test(info_inches 0 "23 joints \\+ 7 End Sites, 72 channels; 1064 frames.*units: in \\(guessed.*up axis: Y.*rShldr +<- RightArm +\\(alias\\)"
                   info ${zoo}/pymo_walk_120fps.bvh)
inbetween_cli_test(info_zup_mm_json 0 "\"unit\":\"mm\".*\"up\":\\{\"axis\":\"Z\"" info --json ${zoo}/video2bvh_zup_mm.bvh)
inbetween_cli_test(info_positions 0 "wrote .*zoo-positions.csv: 9 frames × 28 joints"
                   info ${zoo}/xsens_mvn_tpose.bvh --positions ${scratch}/zoo-positions.csv)
inbetween_cli_test(info_positions_one_file nonzero "--positions: give exactly one .bvh file"
                   info ${zoo}/xsens_mvn_tpose.bvh ${zoo}/xsens_mvn_tpose.bvh --positions p.csv)
inbetween_cli_test(info_broken_names_line nonzero "broken.bvh:11" info broken.bvh)
inbetween_cli_test(info_bad_units nonzero "flag --units: unit 'furlong' is not one of mm, cm" info ${zoo}/xsens_mvn_tpose.bvh --units furlong)
inbetween_cli_test(info_bad_up nonzero "flag --up: up axis 'X' is not one of Y, -Y, Z, -Z" info ${zoo}/xsens_mvn_tpose.bvh --up X)
inbetween_cli_test(info_missing_mapping nonzero "flag --mapping: nope.json: cannot open" info ${zoo}/xsens_mvn_tpose.bvh --mapping nope.json)
inbetween_cli_test(generate_foreign_rig 0 "wrote .*zoo-gen.csv: artnplus on the clip's 27 joints, frames 100..114, fit"
                   generate --model ${shipped_default_m30} --clip ${zoo}/momask_template22_m.bvh --start 100 --out ${scratch}/zoo-gen.csv)
inbetween_cli_test(generate_foreign_end_range nonzero "--end: 800 is out of range"
                   generate --model ${shipped_default_m30} --clip ${zoo}/momask_template22_m.bvh --start 700 --end 800)
inbetween_cli_test(render_foreign_rig 0 "wrote .*zoo-render.png: panel.*frames 300..329"
                   render --model ${shipped_default_m30} --clip ${zoo}/pymo_walk_120fps.bvh --start 300 --out ${scratch}/zoo-render.png)
# N and F count the clip's own frames whatever the rates: the profile of a 30 fps rig with the
# 120 fps model spans frames 100..107 (f = 30 model frames), an acLSTM clip at 120 fps with the
# 30 fps general model 1 s = frames 400..520 (f = 31); the keys are core/clip_keys.hpp's.
inbetween_cli_test(render_profile_of_a_30fps_rig 0 "wrote .*zoo-profile.png: panel.*frames 100..107 of .*the network's f = 30\n"
                   render --model ${shipped_default_m30} --clip ${zoo}/mocapbank_biovision_crlf.bvh --start 100
                   --skeleton profile --out ${scratch}/zoo-profile.png)
inbetween_cli_test(render_own_rig_at_another_rate 0 "wrote .*general-render.png: panel.*frames 400..520 of .*the network's f = 31\n"
                   render --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors
                   --clip ${INBETWEEN_DATA_DIR}/martial/03.bvh --start 400 --out ${scratch}/general-render.png)
inbetween_cli_test(export_foreign_rig 0 "wrote .*zoo-export.bvh: artnplus, frames 400..424 of .*rokoko_dance_100fps.bvh \\(25 frames, 73 joints\\).*generated directions"
                   export --model ${shipped_default_m30} --clip ${zoo}/rokoko_dance_100fps.bvh --start 400 --out ${scratch}/zoo-export.bvh)
inbetween_cli_test(export_splice_native 0 "spliced into the whole clip \\(2750 frames, 57 joints\\).*jump at the keys: largest per-joint velocity change [0-9.]+ cm/frame at the keys, [0-9.]+ cm/frame elsewhere in the clip \\(outside the transition\\)\n"
                   export --clip ${INBETWEEN_DATA_DIR}/martial/03.bvh --start 1200 --splice --method inter --out ${scratch}/spliced.bvh)
# A 5 fps clip (12 frames, hip → spine → head, no mapping the model can use): the default span is
# the general model's 1 s, 6 frames; a span that does not fit says how to choose one.
file(WRITE ${scratch}/five-fps.bvh "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n  JOINT spine\n  {\n    OFFSET 0 20 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT head\n    {\n      OFFSET 0 30 0\n      CHANNELS 3 Zrotation Xrotation Yrotation\n      End Site\n      {\n        OFFSET 0 10 0\n      }\n    }\n  }\n}\nMOTION\nFrames: 12\nFrame Time: 0.2\n0 90 0 0 0 0 0 0 0 0 0 0\n0 91 0 0 3 0 5 0 0 0 0 2\n0 92 0 0 6 0 10 0 0 0 0 4\n0 93 0 0 9 0 15 0 0 0 0 6\n0 94 0 0 12 0 20 0 0 0 0 8\n0 95 0 0 15 0 25 0 0 0 0 10\n0 96 0 0 18 0 30 0 0 0 0 12\n0 97 0 0 21 0 35 0 0 0 0 14\n0 98 0 0 24 0 40 0 0 0 0 16\n0 99 0 0 27 0 45 0 0 0 0 18\n0 100 0 0 30 0 50 0 0 0 0 20\n0 101 0 0 33 0 55 0 0 0 0 22\n")
inbetween_cli_test(export_low_fps_default_span_is_a_second 0 "wrote .*five-fps-out.bvh: inter, frames 0\\.\\.5 "
                   export --clip ${scratch}/five-fps.bvh --start 0 --method inter --out ${scratch}/five-fps-out.bvh)
inbetween_cli_test(export_span_too_long_says_how_to_choose 2 "--frames: 20 is out of range \\[3, 12\\]: frames 0 … 11 are left; choose the span with --end E"
                   export --clip ${scratch}/five-fps.bvh --start 0 --frames 20 --method inter --out ${scratch}/five-fps-out.bvh)
# A pose needs one frame: render --mode pose draws a 2-frame pose file (ground truth alone) and a
# 12-frame clip without being told --frames.
file(WRITE ${scratch}/two-frame-pose.bvh "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n  JOINT spine\n  {\n    OFFSET 0 20 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 30 0\n    }\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.0333333\n0 90 0 0 0 0 0 0 0\n0 90 0 0 0 0 10 0 0\n")
inbetween_cli_test(render_pose_of_a_two_frame_file 0 "wrote .*pose2.png: pose, 720x720, frames 0\\.\\.1 of .*two-frame-pose.bvh, methods gt\n"
                   render --mode pose --clip ${scratch}/two-frame-pose.bvh --out ${scratch}/pose2.png)
inbetween_cli_test(render_pose_of_a_short_clip 0 "wrote .*pose12.png: pose, .*frames 0\\.\\.11 of .*five-fps.bvh, methods gt,inter"
                   render --mode pose --clip ${scratch}/five-fps.bvh --out ${scratch}/pose12.png)
inbetween_cli_test(render_pose_two_frames_names_the_methods 2 "has 2 frames from --start 0, too few for a transition \\(3\\); --mode pose draws it with --methods gt"
                   render --mode pose --clip ${scratch}/two-frame-pose.bvh --methods gt,inter --out ${scratch}/pose2.png)
# A user's own clip named as the test clip, with a model whose recipe names other clips.
# (Registered where the data is: the copy is made when CMake configures.)
if(EXISTS ${INBETWEEN_DATA_DIR}/indian/04.bvh)
  file(MAKE_DIRECTORY ${scratch}/own)
  file(COPY_FILE ${INBETWEEN_DATA_DIR}/indian/04.bvh ${scratch}/own/15.bvh ONLY_IF_DIFFERENT)
  inbetween_cli_test(eval_own_test_clip 0 "test animations \\(file, test clip 15.bvh split\\)"
                     eval --model ${PROJECT_SOURCE_DIR}/assets/models/indian-30.safetensors --test-clip 15.bvh
                     ${scratch}/own/15.bvh --stride 60)
endif()
inbetween_cli_test(eval_bad_handover 2 "flag --handover: 'soft' is not one of hard, blend"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors x --handover soft)
inbetween_cli_test(export_needs_out nonzero "--out OUT.bvh is required" export --clip x.bvh)
inbetween_cli_test(export_bad_method nonzero "--method: 'best' is not one of" export --clip x.bvh --out o.bvh --method best)
inbetween_cli_test(export_end_and_frames nonzero "give --end or --frames, not both" export --clip x.bvh --out o.bvh --end 9 --frames 5)
# Every zoo file draws on its own skeleton; those long enough for the model's duration also get
# INTER, HERMITE, ARTN and ARTN+ drawn on it.
foreach(f makehuman_tpose xsens_mvn_tpose)
  inbetween_cli_test(render_zoo_${f} 0 "wrote .*zoo-${f}.png: pose"
                     render --clip ${zoo}/${f}.bvh --methods gt --mode pose --out ${scratch}/zoo-${f}.png)
endforeach()
foreach(f mocapbank_biovision_crlf pymo_walk_120fps cmu_cgspeed_mixed_eol cmu_amc2bvh_jumping_jacks animdrawings_dab_zup
          rokoko_dance_100fps video2bvh_zup_mm momask_smpl24_cm momask_template22_m sl_poser_walk_noindent bvhio_rotonly_root_m)
  inbetween_cli_test(render_zoo_${f} 0 "wrote .*zoo-${f}.png: panel"
                     render --model ${shipped_default_m30} --clip ${zoo}/${f}.bvh --start 10
                     --methods gt,inter,hermite,artn,artn+ --out ${scratch}/zoo-${f}.png)
endforeach()

# The general model (README "The general model"): lengths, the take split and SLERP, wrong input named.
inbetween_cli_test(dataset_min_frames_above_frames 2 "--min-frames: 70 is outside \\[3, --frames = 60\\]"
                   dataset --frames 60 --min-frames 70 ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(dataset_clip_list_needs_take_split 2 "a list of clips needs --split take"
                   dataset --split file --test-clip 08.bvh,09.bvh ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(dataset_take_split_two_names_in_a_group 1 "two clips of take group martial are named"
                   dataset --split take --test-clip martial/08.bvh,martial/07.bvh ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(eval_length_outside_the_model 2 "flag --length: 61 frames is outside the lengths the model covers, \\[5, 60\\]"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors --length 61 ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(eval_length_of_a_fixed_model 2 "flag --length: 15 frames is outside the lengths the model covers, \\[30, 30\\]"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/martial-30.safetensors --length 15 ${INBETWEEN_DATA_DIR}/martial)
inbetween_cli_test(eval_general_has_slerp_and_the_field_metrics 0 "\\| NPSS \\(global quaternions\\) \\|"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors --length 15 --stride 60
                   --on test ${INBETWEEN_DATA_DIR}/martial ${INBETWEEN_DATA_DIR}/indian)
# --feet clean: every method foot-cleaned before it is measured, and the table says so; a wrong value names the flag.
inbetween_cli_test(eval_feet_clean 0 "feet: every method's motion foot-cleaned before every measure \\(--feet clean.*\\| foot skate \\(cm per planted frame\\) \\|"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors --length 15 --stride 60
                   --on test --feet clean ${INBETWEEN_DATA_DIR}/martial ${INBETWEEN_DATA_DIR}/indian)
inbetween_cli_test(eval_feet_clean_json 0 "\"feet\": *\"clean\""
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors --length 15 --stride 60
                   --on test --feet clean --json ${INBETWEEN_DATA_DIR}/martial ${INBETWEEN_DATA_DIR}/indian)
inbetween_cli_test(eval_bad_feet 2 "flag --feet: 'dirty' is not one of clean, default, none"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors x --feet dirty)
# The clip's velocity at the keys and the foot clean-up: flags of generate, export and eval.
inbetween_cli_test(eval_key_velocity_json 0 "\"key_velocity\": *\"clip\""
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors --length 15 --stride 60
                   --on test --key-velocity clip --json ${INBETWEEN_DATA_DIR}/martial ${INBETWEEN_DATA_DIR}/indian)
inbetween_cli_test(eval_key_velocity_window_alone 2 "flag --key-velocity-window needs --key-velocity clip"
                   eval --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors x --key-velocity-window 0.2)
inbetween_cli_test(generate_bad_feet 2 "flag --feet: 'bogus' is not one of default, none"
                   generate --model ${PROJECT_SOURCE_DIR}/assets/models/general.safetensors
                   --clip ${INBETWEEN_DATA_DIR}/martial/03.bvh --start 0 --feet bogus)
inbetween_cli_test(export_match_velocity_against_none 2 "--match-velocity and --key-velocity none contradict each other"
                   export --clip ${INBETWEEN_DATA_DIR}/martial/03.bvh --start 100 --out ${CMAKE_CURRENT_BINARY_DIR}/kv.bvh
                   --match-velocity --key-velocity none)
inbetween_cli_test(export_says_the_velocity_is_the_clips 0 "velocity at the keys: the clip's"
                   export --clip ${INBETWEEN_DATA_DIR}/martial/03.bvh --start 100 --splice --method inter
                   --out ${CMAKE_CURRENT_BINARY_DIR}/kv.bvh)
# Only --end given near the clip's end: the default span (which would run past the clip) is not checked.
inbetween_cli_test(export_end_near_the_clips_end 0 "wrote .*frames 2740\\.\\.2749"
                   export --model ${PROJECT_SOURCE_DIR}/assets/models/martial-30.safetensors
                   --clip ${INBETWEEN_DATA_DIR}/martial/03.bvh --start 2740 --end 2749 --method inter --out ${scratch}/end-near.bvh)

# dataset --export: train's flags, its own flags checked, and a small export of real clips.
inbetween_cli_test(dataset_export_help 0 "--shard-mb N +at most this many MB" dataset --export x --help)
inbetween_cli_test(dataset_export_needs_value 2 "flag --export needs a value" dataset x --export)
inbetween_cli_test(dataset_export_bad_shard 2 "flag --shard-mb: 0 is out of range \\[1, " dataset x --export ${scratch}/never --shard-mb 0)
inbetween_cli_test(dataset_export_bad_train_flag 2 "flag --loss: loss \"cm\" is not one of" dataset x --export ${scratch}/never --loss cm)
inbetween_cli_test(dataset_export_writes 0 "exported [0-9]+ training and [0-9]+ validation sequences, 1 shard"
                   dataset ${INBETWEEN_DATA_DIR}/martial --export ${scratch}/export-small --fps 30 --frames 12 --min-frames 5
                   --hidden 16 --test-clip 08.bvh --validation-clip 09.bvh --export-epochs 1)
