# cli.cmake - the executable on bad input: exit code 2 and one message naming the file, the
# JSON path, the value and what was expected; no outputs written. Included from
# tests/CMakeLists.txt. The fixtures in tests/cli/bad/ are copies of assets/rovers/exomars.json
# and assets/scenarios/flat_hard.json with one thing broken each.
set(ROVERLAB_CLI_EXPECT bash ${CMAKE_SOURCE_DIR}/tests/cli/expect_error.sh $<TARGET_FILE:roverlab>)
set(ROVERLAB_CLI_BAD ${CMAKE_SOURCE_DIR}/tests/cli/bad)
set(ROVERLAB_CLI_ASSETS --assets ${CMAKE_SOURCE_DIR}/assets)
set(ROVERLAB_CLI_OUT ${CMAKE_BINARY_DIR}/cli_out)

# ---- JSON syntax and structure ---------------------------------------------------------------
# a missing comma at the end of line 5: cJSON stops at the next token, line 6 column 3
add_test(NAME cli_malformed_json COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_malformed.json: $:" "malformed JSON" "line 6, column 3" "expected valid JSON"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_malformed.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/malformed_json)
add_test(NAME cli_unknown_key COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "rover_unknown_key.json: $.bodies[1].shape.colide:" "unknown key \"colide\"" "expected one of"
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/rover_unknown_key.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/unknown_key)
add_test(NAME cli_wrong_type COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "rover_wrong_type.json: $.joints[0].passive:" "\"yes\"" "expected true or false"
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/rover_wrong_type.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/wrong_type)
# a key holding a newline (an escaped \n, valid JSON): the message must stay on one line
add_test(NAME cli_newline_in_key COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_newline_key.json: $." "unknown key" "expected one of"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_newline_key.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/newline_in_key)
add_test(NAME cli_missing_field COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_missing_duration.json: $.duration_s:" "missing required field" "expected a positive number"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_missing_duration.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/missing_field)

# ---- values out of range ---------------------------------------------------------------------
add_test(NAME cli_zero_length COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "rover_zero_length.json: $.bodies[3].parts[0].length:" "value 0" "expected a positive number in m"
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/rover_zero_length.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/zero_length)
add_test(NAME cli_negative_mass COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "rover_negative_mass.json: $.bodies[0].parts[2].mass:" "value -0.6" "expected a positive number in kg"
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/rover_negative_mass.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/negative_mass)
# JSON has no NaN or infinity: 1e999 parses as inf, and an expression can give NaN
add_test(NAME cli_infinite_number COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_inf_number.json: $.duration_s:" "inf" "expected a positive number"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_inf_number.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/infinite_number)
add_test(NAME cli_nan_expression COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_nan_expr.json: $.ground.friction:" "\"0/0\"" "nan" "expected a finite number"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_nan_expr.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/nan_expression)
# finite inputs whose mass model overflows (wheel_density 1e308): the total mass is inf
add_test(NAME cli_mass_overflow COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "rover_mass_overflow.json" "expected"
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/rover_mass_overflow.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/mass_overflow)
add_test(NAME cli_inverted_limits COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "rover_inverted_limits.json: $.joints[2].limits_deg:" "[20, -20]" "expected lower < upper"
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/rover_inverted_limits.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/inverted_limits)

# ---- files -----------------------------------------------------------------------------------
add_test(NAME cli_missing_file COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "no_such_rover.json: $:" "cannot open the file" "expected a readable JSON file"
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/no_such_rover.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/missing_file)
# unreadable: a directory given as the scenario file fails for root too (chmod does not)
add_test(NAME cli_unreadable_file COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "${ROVERLAB_CLI_BAD}: $:" "expected a readable JSON file"
  -- sim ${ROVERLAB_CLI_BAD} ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/unreadable_file)
# unreadable by permissions: a chmod 000 copy; skipped when running as root (root reads it)
add_test(NAME cli_unreadable_file_chmod COMMAND sh -c
  "if [ \"$(id -u)\" = 0 ]; then echo 'skipped: running as root, chmod 000 does not stop root from reading'; exit 77; fi
   mkdir -p \"$2\" && rm -f \"$2/rover.json\" && cp \"$1\" \"$2/rover.json\" && chmod 000 \"$2/rover.json\" || exit 1
   shift 2; exec \"$@\""
  sh ${CMAKE_SOURCE_DIR}/assets/rovers/exomars.json ${ROVERLAB_CLI_OUT}/unreadable_file_chmod
  ${ROVERLAB_CLI_EXPECT} 2 "unreadable_file_chmod/rover.json: $:" "cannot open the file" "expected a readable JSON file"
  -- sim flat_hard --rover ${ROVERLAB_CLI_OUT}/unreadable_file_chmod/rover.json ${ROVERLAB_CLI_ASSETS}
     --out ${ROVERLAB_CLI_OUT}/unreadable_file_chmod/out)
set_tests_properties(cli_unreadable_file_chmod PROPERTIES SKIP_RETURN_CODE 77)

# ---- names -----------------------------------------------------------------------------------
add_test(NAME cli_unknown_rover_scenario COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_unknown_rover.json: $.rover:" "\"curiosity\"" "unknown rover family" "expected one of"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_unknown_rover.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/unknown_rover_scenario)
add_test(NAME cli_unknown_rover_flag COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--rover \"curiosity\"" "unknown rover family" "expected one of"
  -- sim flat_hard --rover curiosity ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/unknown_rover_flag)
add_test(NAME cli_set_unknown_parameter COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set wheel_radiuz=0.1:" "unknown parameter \"wheel_radiuz\"" "exomars.json" "expected one of"
  -- sim flat_hard --set wheel_radiuz=0.1 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_unknown_parameter)
add_test(NAME cli_set_malformed COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set \"wheel_radius\"" "expected name=value"
  -- sim flat_hard --set wheel_radius ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_malformed)
add_test(NAME cli_set_bad_value COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set wheel_radius:" "\"0.1x\"" "expected a finite number"
  -- sim flat_hard --set wheel_radius=0.1x ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_bad_value)
add_test(NAME cli_cyclic_expression COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_cyclic.json: $.derived.mu_a:" "\"mu_a\"" "cyclic"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_cyclic.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/cyclic_expression)
add_test(NAME cli_unknown_name COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_unknown_name.json: $.ground.friction:" "\"muu\"" "unknown name 'muu'"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_unknown_name.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/unknown_name)

# ---- a good run: exit 0, telemetry.csv and metrics.json written ------------------------------
add_test(NAME cli_run_ok COMMAND ${ROVERLAB_CLI_EXPECT} 0
  "exomars on flat_hard:" "telemetry.csv" "metrics.json"
  -- sim flat_hard --duration 3 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/run_ok)

set_tests_properties(
  cli_malformed_json cli_unknown_key cli_wrong_type cli_newline_in_key cli_missing_field cli_zero_length
  cli_negative_mass cli_infinite_number cli_nan_expression cli_mass_overflow cli_inverted_limits
  cli_missing_file cli_unreadable_file cli_unreadable_file_chmod cli_unknown_rover_scenario
  cli_unknown_rover_flag cli_set_unknown_parameter cli_set_malformed cli_set_bad_value
  cli_cyclic_expression cli_unknown_name cli_run_ok
  PROPERTIES LABELS cli TIMEOUT 120)

# ---- soils, soil models and the wheel test bed -----------------------------------------------
# fixtures: copies of assets/soils/lete_sand.json and assets/scenarios/mixed_soil.json with one
# thing broken each; soil files are given to `sim flat_soft --soil FILE`
set(ROVERLAB_CLI_PLUGINS ${ROVERLAB_PLUGINS_BUILD})
add_test(NAME cli_soil_negative_kc COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "soil_negative_kc.json: $.parameters.kc.value:" "value -102000" "expected kc >= 0 [N/m^(n+1)]"
  -- sim flat_soft --soil ${ROVERLAB_CLI_BAD}/soil_negative_kc.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/soil_negative_kc)
add_test(NAME cli_soil_phi_95 COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "soil_phi_95.json: $.parameters.phi_deg.value:" "value 95" "expected phi_deg in (0, 90) [deg]"
  -- sim flat_soft --soil ${ROVERLAB_CLI_BAD}/soil_phi_95.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/soil_phi_95)
add_test(NAME cli_soil_n_zero COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "soil_n_zero.json: $.parameters.n.value:" "value 0" "expected n in (0, 3]"
  -- sim flat_soft --soil ${ROVERLAB_CLI_BAD}/soil_n_zero.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/soil_n_zero)
# the same file through the wheel test bed
add_test(NAME cli_soil_K_zero COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "soil_K_zero.json: $.parameters.K.value:" "value 0" "expected K > 0 [m]"
  -- wheel --soil ${ROVERLAB_CLI_BAD}/soil_K_zero.json ${ROVERLAB_CLI_ASSETS})
# a model no plugin folder holds: the message names the soil file and its $.model, the plugin
# it looked for and the folders it searched
add_test(NAME cli_soil_unknown_model COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "soil_unknown_model.json: $.model:" "\"no_such_model\"" "no_such_model.so"
  "searched: " "${ROVERLAB_CLI_PLUGINS}" "ROVERLAB_PLUGIN_PATH"
  -- sim flat_soft --soil ${ROVERLAB_CLI_BAD}/soil_unknown_model.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/soil_unknown_model)
add_test(NAME cli_model_flag_unknown COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--model" "\"no_such_model\"" "no_such_model.so" "searched: " "${ROVERLAB_CLI_PLUGINS}"
  -- sim flat_soft --model no_such_model ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/model_flag_unknown)
# a --soil name with no file: the soils there are listed
add_test(NAME cli_soil_flag_missing_file COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--soil \"no_such_soil\": unknown soil" "no file ${CMAKE_SOURCE_DIR}/assets/soils/no_such_soil.json"
  "expected one of clayey_soil, dry_sand, hard, lete_sand, lunar_nominal, mars_simulant, toyoura_sand"
  -- sim flat_soft --soil no_such_soil ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/soil_flag_missing_file)
add_test(NAME cli_sim_set_model_parameter COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "soil model bekker_wong: --set quad_points=99:" "expected 2 to 16"
  -- sim flat_soft --set quad_points=99 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/sim_set_model_parameter)
add_test(NAME cli_patch_inverted COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_patch_inverted.json: $.terrain.patches[1].x_m:" "value [3, 2.2]" "expected [low, high] with low < high"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_patch_inverted.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/patch_inverted)
add_test(NAME cli_wheel_no_soil COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "roverlab wheel: --soil is required" "a name in assets/soils or a soil file"
  -- wheel ${ROVERLAB_CLI_ASSETS})
add_test(NAME cli_wheel_slip_range COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--slip \"0:2:5\":" "slip 1.5" "expected values in (-0.9, 1]"
  -- wheel --soil lete_sand --slip 0:2:5 ${ROVERLAB_CLI_ASSETS})
add_test(NAME cli_wheel_rigid_soil COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "soil hard uses the rigid model" "the test bed needs a soft-soil model"
  -- wheel --soil hard ${ROVERLAB_CLI_ASSETS})
add_test(NAME cli_wheel_set_unknown COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set no_such" "unknown name" "expected a parameter of soil lete_sand or of model bekker_wong"
  -- wheel --soil lete_sand --set no_such=1 ${ROVERLAB_CLI_ASSETS})

# ---- soils: good runs ------------------------------------------------------------------------
# the built plugins are found and listed (each as "NAME  (PATH/NAME.so, ABI N)"), none refused
add_test(NAME cli_plugins_list COMMAND sh -c
  "out=$(\"$0\" plugins) || { echo \"roverlab plugins exited with $?\"; exit 1; }
   printf '%s\\n' \"$out\"
   for m in rigid bekker_wong bekker_closed; do
     printf '%s\\n' \"$out\" | grep -q \"^$m  (.*/$m\\.so, ABI \" || { echo \"FAIL: $m not listed\"; exit 1; }
   done
   if printf '%s\\n' \"$out\" | grep -q 'not loaded'; then echo 'FAIL: a plugin was refused'; exit 1; fi"
  $<TARGET_FILE:roverlab>)
add_test(NAME cli_wheel_csv COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/check_wheel_csv.sh
  ${ROVERLAB_CLI_OUT}/wheel.csv 1 -- $<TARGET_FILE:roverlab>
  wheel --soil lete_sand --slip 0.2 --duration 4 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/wheel.csv)

# wheel: an unknown option is called unknown, with or without a value after it
add_test(NAME cli_wheel_unknown_option COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "roverlab wheel: unknown option \"--bogus\"" "roverlab wheel --help"
  -- wheel --soil lete_sand ${ROVERLAB_CLI_ASSETS} --bogus)
add_test(NAME cli_wheel_unknown_option_value COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "roverlab wheel: unknown option \"--radious\"" "roverlab wheel --help"
  -- wheel --soil lete_sand --radious 0.1 ${ROVERLAB_CLI_ASSETS})
# output errors exit 1: a folder that cannot be made (a file stands in its way), a full disk
add_test(NAME cli_wheel_out_unwritable COMMAND sh -c
  "mkdir -p \"$1\" && : > \"$1/a_file\" || exit 1; shift; exec \"$@\""
  sh ${ROVERLAB_CLI_OUT}/wheel_unwritable ${ROVERLAB_CLI_EXPECT} 1
  "roverlab wheel: --out ${ROVERLAB_CLI_OUT}/wheel_unwritable/a_file/wheel.csv: cannot write" "Not a directory"
  -- wheel --soil lete_sand --slip 0.3 --duration 1 ${ROVERLAB_CLI_ASSETS}
     --out ${ROVERLAB_CLI_OUT}/wheel_unwritable/a_file/wheel.csv)
# 12 s at slip 0.3 settles on LETE sand: no warning lines, the write error is the one message
add_test(NAME cli_wheel_out_full COMMAND ${ROVERLAB_CLI_EXPECT} 1
  "roverlab wheel: /dev/full: write error"
  -- wheel --soil lete_sand --slip 0.3 --duration 12 ${ROVERLAB_CLI_ASSETS} --out /dev/full)
add_test(NAME cli_wheel_stdout_full COMMAND sh -c
  "\"$0\" wheel --soil lete_sand --slip 0.3 --duration 12 --assets \"$1\" > /dev/full 2> \"$2\"; rc=$?
   cat \"$2\"; [ $rc = 1 ] || { echo \"FAIL: exit $rc, expected 1\"; exit 1; }
   grep -q 'standard output: write error' \"$2\" || { echo 'FAIL: no write error message'; exit 1; }"
  $<TARGET_FILE:roverlab> ${CMAKE_SOURCE_DIR}/assets ${ROVERLAB_CLI_OUT}/wheel_stdout_full.err)
# the output folder is made, as sim makes its own
add_test(NAME cli_wheel_out_folder COMMAND sh -c
  "rm -rf \"$1\" && shift && exec \"$@\""
  sh ${ROVERLAB_CLI_OUT}/wheel_new_folder
  bash ${CMAKE_SOURCE_DIR}/tests/cli/check_wheel_csv.sh ${ROVERLAB_CLI_OUT}/wheel_new_folder/a/b/wheel.csv 1
  -- $<TARGET_FILE:roverlab> wheel --soil lete_sand --slip 0.3 --duration 2 ${ROVERLAB_CLI_ASSETS}
     --out ${ROVERLAB_CLI_OUT}/wheel_new_folder/a/b/wheel.csv)
# warnings: dry sand at slip 0.7 sinks 0.43 r: flagged in the warnings column and on stderr,
# still exit 0; LETE sand at slip 0.3 over 12 s is not flagged
add_test(NAME cli_wheel_warnings COMMAND sh -c
  "\"$0\" wheel --soil dry_sand --slip 0.7 --duration 12 --assets \"$1\" --out \"$2\" 2> \"$3\" || { echo \"FAIL: exit $?\"; exit 1; }
   cat \"$2\" \"$3\"
   tail -n 1 \"$2\" | grep -q ',deep_sinkage' || { echo 'FAIL: no deep_sinkage in the warnings column'; exit 1; }
   grep -q '^roverlab wheel: warning: slip 0.7: sinkage .* of the radius, beyond 0.30' \"$3\" || { echo 'FAIL: no warning on stderr'; exit 1; }
   \"$0\" wheel --soil lete_sand --slip 0.3 --duration 12 --assets \"$1\" --out \"$2\" 2> \"$3\" || exit 1
   cat \"$2\" \"$3\"
   tail -n 1 \"$2\" | grep -q ',$' || { echo 'FAIL: LETE sand at 0.3 flagged'; exit 1; }
   if grep -q 'warning:' \"$3\"; then echo 'FAIL: a warning on stderr for LETE sand at 0.3'; exit 1; fi"
  $<TARGET_FILE:roverlab> ${CMAKE_SOURCE_DIR}/assets ${ROVERLAB_CLI_OUT}/wheel_warnings.csv
  ${ROVERLAB_CLI_OUT}/wheel_warnings.err)

set_tests_properties(
  cli_wheel_unknown_option cli_wheel_unknown_option_value cli_wheel_out_unwritable
  cli_wheel_out_full cli_wheel_stdout_full cli_wheel_out_folder cli_wheel_warnings
  PROPERTIES LABELS "cli;soil" TIMEOUT 120)

set_tests_properties(
  cli_soil_negative_kc cli_soil_phi_95 cli_soil_n_zero cli_soil_K_zero cli_soil_unknown_model
  cli_model_flag_unknown cli_soil_flag_missing_file cli_sim_set_model_parameter cli_patch_inverted
  cli_wheel_no_soil cli_wheel_slip_range cli_wheel_rigid_soil cli_wheel_set_unknown
  cli_plugins_list cli_wheel_csv
  PROPERTIES LABELS "cli;soil" TIMEOUT 120)

# ---- relief, stones and variations -----------------------------------------------------------
# fixtures: copies of assets/scenarios/gaussian_stones.json and plane_stones.json with one thing
# broken each; dem_8bit.png (a valid 8-bit greyscale PNG, written by tests/cli/make_png8.py) and
# dem_ragged.csv are elevation models of the wrong kind. The relief file and the stone field
# are read when the run is built: still bad input, exit 2 and no outputs.
add_test(NAME cli_relief_sigma_negative COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_sigma_negative.json: $.terrain.relief.sigma_m:" "value \"sigma\" = -0.02" "expected a non-negative number in m"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_sigma_negative.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/relief_sigma_negative)
add_test(NAME cli_relief_corr_zero COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_corr_zero.json: $.terrain.relief.corr_length_m:" "value \"corr\" = 0" "expected a positive number in m"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_corr_zero.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/relief_corr_zero)
# 200 stones per m^2 of 0.2 to 0.3 m on 4.8 m x 3.6 m: 3456 asked for, under a hundred fit
add_test(NAME cli_stones_too_full COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_stones_too_full.json: $.stones:" "placed " " of 3456" "the region is too full" "density 200 per m^2"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_stones_too_full.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/stones_too_full)
add_test(NAME cli_stones_dmax_lt_dmin COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_stones_dmax_lt_dmin.json: $.stones.d_max_m:" "value 0.05" "expected at least d_min_m (0.3 m)"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_stones_dmax_lt_dmin.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/stones_dmax_lt_dmin)
add_test(NAME cli_stones_burial COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_stones_burial.json: $.stones.burial:" "value 0.95" "expected a buried share from 0 to 0.9"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_stones_burial.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/stones_burial)
add_test(NAME cli_dem_png_8bit COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_dem_8bit.json: $.terrain.relief.file:" "bad/dem_8bit.png:" "8-bit greyscale" "expected a 16-bit greyscale PNG"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_dem_8bit.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/dem_png_8bit)
add_test(NAME cli_dem_csv_ragged COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_dem_ragged.json: $.terrain.relief.file:" "bad/dem_ragged.csv:" "line 3: 3 values" "expected 4 like line 2"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_dem_ragged.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/dem_csv_ragged)
add_test(NAME cli_dem_missing_file COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_dem_missing.json: $.terrain.relief.file:" "bad/no_such_dem.png:" "cannot open" "expected a readable 16-bit greyscale PNG"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_dem_missing.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/dem_missing_file)
add_test(NAME cli_variation_unknown_name COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_unknown_variation.json: $.variations.densty:" "unknown name \"densty\"" "expected soil, gravity or a parameter of $.parameters"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_unknown_variation.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/variation_unknown_name)
add_test(NAME cli_variant_out_of_range COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "gaussian_stones.json: --variant 99:" "expected 1 to 6" "roverlab scenarios"
  -- sim gaussian_stones --variant 99 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/variant_out_of_range)
add_test(NAME cli_variant_zero COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--variant \"0\":" "expected a positive number"
  -- sim gaussian_stones --variant 0 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/variant_zero)
add_test(NAME cli_variant_not_a_number COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--variant \"x\":" "expected a positive number"
  -- sim gaussian_stones --variant x ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/variant_not_a_number)
add_test(NAME cli_scenarios_unknown COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "roverlab scenarios: unknown scenario \"no_such\":" "expected a file in ${CMAKE_SOURCE_DIR}/assets/scenarios or a path to a scenario file"
  -- scenarios no_such ${ROVERLAB_CLI_ASSETS})

# ---- relief, stones and variations: good runs ------------------------------------------------
set(ROVERLAB_CLI_CHECK_SCENARIOS bash ${CMAKE_SOURCE_DIR}/tests/cli/check_scenarios.sh)
add_test(NAME cli_scenarios_list COMMAND ${ROVERLAB_CLI_CHECK_SCENARIOS} list
  $<TARGET_FILE:roverlab> ${CMAKE_SOURCE_DIR}/assets)
add_test(NAME cli_scenarios_variants COMMAND ${ROVERLAB_CLI_CHECK_SCENARIOS} variants
  $<TARGET_FILE:roverlab> ${CMAKE_SOURCE_DIR}/assets gaussian_stones 6)
add_test(NAME cli_sim_variant COMMAND ${ROVERLAB_CLI_CHECK_SCENARIOS} metrics
  ${ROVERLAB_CLI_OUT}/variant2 2 stone_seed=2 -- $<TARGET_FILE:roverlab>
  sim plane_stones --variant 2 --duration 4 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/variant2)

set_tests_properties(
  cli_relief_sigma_negative cli_relief_corr_zero cli_stones_too_full cli_stones_dmax_lt_dmin
  cli_stones_burial cli_dem_png_8bit cli_dem_csv_ragged cli_dem_missing_file
  cli_variation_unknown_name cli_variant_out_of_range cli_variant_zero cli_variant_not_a_number
  cli_scenarios_unknown cli_scenarios_list cli_scenarios_variants cli_sim_variant
  PROPERTIES LABELS "cli;scenario" TIMEOUT 120)

# paths inside a scenario file are relative to that file, wherever roverlab runs
add_test(NAME cli_scenario_relative_paths
  COMMAND $<TARGET_FILE:roverlab> sim ${CMAKE_SOURCE_DIR}/tests/cli/rel/relative_paths.json
          --assets ${CMAKE_SOURCE_DIR}/assets --out ${ROVERLAB_CLI_OUT}/relative_paths --quiet
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
# a directory where a file is expected: the message says so
add_test(NAME cli_directory_as_file COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "tests/cli/bad:" "read error (it is a directory)" "expected a readable JSON file"
  -- sim ${CMAKE_SOURCE_DIR}/tests/cli/bad ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/directory_as_file)
set_tests_properties(cli_scenario_relative_paths cli_directory_as_file PROPERTIES LABELS "cli")
# --terrain writes the pictures and the heightmap's import object
add_test(NAME cli_sim_terrain_pictures COMMAND bash -c
  "$<TARGET_FILE:roverlab> sim flat_soft --duration 4 --terrain --quiet --assets ${CMAKE_SOURCE_DIR}/assets --out ${ROVERLAB_CLI_OUT}/terrain && test -s ${ROVERLAB_CLI_OUT}/terrain/terrain.png && test -s ${ROVERLAB_CLI_OUT}/terrain/terrain_height.png && grep -q '\"type\":[[:space:]]*\"dem\"' ${ROVERLAB_CLI_OUT}/terrain/terrain_height.json")
set_tests_properties(cli_sim_terrain_pictures PROPERTIES LABELS "cli")
# a variation on a derived name would do nothing: refused
add_test(NAME cli_variation_derived_name COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_derived_variation.json: $.variations.speed:" "unknown name \"speed\"" "not a derived name"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_derived_variation.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/derived_variation)
# --terrain on rigid ground without a grid is bad input, refused before the run
add_test(NAME cli_terrain_without_grid COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--terrain:" "no terrain grid" "expected a scenario with soil or relief"
  -- sim plane_stones --terrain ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/terrain_without_grid)
set_tests_properties(cli_variation_derived_name cli_terrain_without_grid PROPERTIES LABELS "cli;scenario")

# ---- consistent input checks and output errors ------------------------------------------------
set(ROVERLAB_CLI_OUTPUT_ERROR bash ${CMAKE_SOURCE_DIR}/tests/cli/check_output_error.sh $<TARGET_FILE:roverlab>)
add_test(NAME cli_help_unknown_command COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "roverlab help: unknown command \"foo\"" "expected one of sim, wheel, plugins, scenarios"
  -- help foo)
# --speed 0 stands still like --set speed=0
add_test(NAME cli_speed_zero COMMAND ${ROVERLAB_CLI_EXPECT} 0
  "exomars on flat_hard: completed" "distance 0.000 m" "telemetry.csv" "metrics.json"
  -- sim flat_hard --speed 0 --duration 3 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/speed_zero)
add_test(NAME cli_speed_negative COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--speed \"-0.01\"" "expected a speed >= 0 in m/s"
  -- sim flat_hard --speed -0.01 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/speed_negative)
# output errors exit 1 and the file that failed is not listed: a folder that cannot be made
# (below a regular file, which stops root too) and a full disk (the file is a link to /dev/full)
add_test(NAME cli_out_unwritable COMMAND sh -c
  "mkdir -p \"$1\" && : > \"$1/a_file\" && shift && exec \"$@\""
  sh ${ROVERLAB_CLI_OUT}/out_unwritable
  ${ROVERLAB_CLI_EXPECT} 1 "--out ${ROVERLAB_CLI_OUT}/out_unwritable/a_file/run:" "cannot create the folder"
  -- sim flat_hard --duration 3 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/out_unwritable/a_file/run)
add_test(NAME cli_out_full_telemetry COMMAND ${ROVERLAB_CLI_OUTPUT_ERROR}
  ${ROVERLAB_CLI_OUT}/out_full_telemetry telemetry.csv
  -- sim flat_hard --duration 3 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/out_full_telemetry)
add_test(NAME cli_out_full_metrics COMMAND ${ROVERLAB_CLI_OUTPUT_ERROR}
  ${ROVERLAB_CLI_OUT}/out_full_metrics metrics.json
  -- sim flat_hard --duration 3 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/out_full_metrics)
set_tests_properties(cli_help_unknown_command cli_speed_zero cli_speed_negative cli_out_unwritable
  cli_out_full_telemetry cli_out_full_metrics
  PROPERTIES LABELS "cli;input" TIMEOUT 120)

# ---- design parameters and their bounds ------------------------------------------------------
# a bad design value blames the parameter and its bounds, not a quantity derived from it
foreach(v -0.1 0 5)
  add_test(NAME cli_set_wheel_radius_${v} COMMAND ${ROVERLAB_CLI_EXPECT} 2
    "--set wheel_radius=${v}:" "expected a value from 0.05 to 0.5 m" "parameter wheel_radius of rover family \"exomars\""
    "exomars.json: $.parameters.wheel_radius"
    -- sim flat_hard --set wheel_radius=${v} ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_wheel_radius_${v})
  set_tests_properties(cli_set_wheel_radius_${v} PROPERTIES LABELS "cli;input" TIMEOUT 120)
endforeach()
# integer settings refuse 3.5: a rover's and a scenario's
add_test(NAME cli_set_rover_integer COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set grouser_count=3.5:" "expected a whole number from 0 to 60" "parameter grouser_count"
  -- sim flat_hard --set grouser_count=3.5 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_rover_integer)
add_test(NAME cli_set_scenario_integer COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set stone_seed=3.5:" "expected a whole number from 0 to" "parameter stone_seed of scenario gaussian_stones"
  "gaussian_stones.json: $.parameters.stone_seed"
  -- sim gaussian_stones --set stone_seed=3.5 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_scenario_integer)
# rover files: a value outside its own bounds, a misspelt key, a key nothing reads
add_test(NAME cli_rover_param_out_of_bounds COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "rover_param_out_of_bounds.json: $.parameters.wheel_radius.value:" "value 0.8" "expected a value from 0.05 to 0.5 m"
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/rover_param_out_of_bounds.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/rover_param_out_of_bounds)
add_test(NAME cli_rover_misspelt_key COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "rover_misspelt_key.json: $.parameters.wheel_radis:" "used nowhere" "the unknown name \"wheel_radius\"" "expected \"wheel_radius\""
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/rover_misspelt_key.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/rover_misspelt_key)
add_test(NAME cli_rover_unused_parameter COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "rover_unused_parameter.json: $.parameters.wheel_spokes:" "used nowhere" "--set wheel_spokes would change nothing"
  -- sim flat_hard --rover ${ROVERLAB_CLI_BAD}/rover_unused_parameter.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/rover_unused_parameter)
set_tests_properties(cli_set_rover_integer cli_set_scenario_integer cli_rover_param_out_of_bounds
  cli_rover_misspelt_key cli_rover_unused_parameter
  PROPERTIES LABELS "cli;input" TIMEOUT 120)

# ---- the commanded speed ---------------------------------------------------------------------
# beyond the motors' top speed (no-load speed x wheel radius): refused, from either flag
add_test(NAME cli_speed_beyond_motors COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--speed 5:" "expected at most the motors' top speed 0.07125 m/s" "no-load speed 0.5 rad/s x wheel radius 0.1425 m"
  -- sim flat_hard --speed 5 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/speed_beyond_motors)
add_test(NAME cli_set_speed_beyond_motors COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set speed=0.2:" "expected at most the motors' top speed 0.13 m/s" "rover family rocker_bogie"
  -- sim plane_step --rover rocker_bogie --set speed=0.2 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_speed_beyond_motors)
# a scenario that writes its speed as a number takes --set speed like --speed
add_test(NAME cli_set_speed_fixed_scenario COMMAND ${ROVERLAB_CLI_EXPECT} 0
  "exomars on flat_soft:" "telemetry.csv" "metrics.json"
  -- sim flat_soft --set speed=0.01 --duration 3 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_speed_fixed_scenario)
add_test(NAME cli_set_speed_fixed_scenario_fast COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set speed=1:" "expected at most the motors' top speed"
  -- sim flat_soft --set speed=1 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_speed_fixed_scenario_fast)
# a --set name nobody has: every parameter of the run is listed, and a rigid scenario says it
# has no soil
add_test(NAME cli_set_unknown_soft COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set nosuch=1: unknown parameter \"nosuch\"" "of scenario mixed_soil (speed: the commanded speed)"
  "of its soils lete_sand, hard, dry_sand (n, kc, kphi" "of soil model bekker_wong (quad_points, rebound"
  "or of rover family exomars (" "wheel_radius"
  -- sim mixed_soil --set nosuch=1 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_unknown_soft)
add_test(NAME cli_set_soil_parameter_rigid COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--set kphi=600000: unknown parameter \"kphi\"" "of scenario flat_hard (mu, speed)"
  "scenario flat_hard has no soil: soil parameters (n, kc, kphi" "need a soft scenario or --soil S"
  -- sim flat_hard --set kphi=600e3 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_soil_parameter_rigid)
set_tests_properties(cli_speed_beyond_motors cli_set_speed_beyond_motors cli_set_speed_fixed_scenario
  cli_set_speed_fixed_scenario_fast cli_set_unknown_soft cli_set_soil_parameter_rigid
  PROPERTIES LABELS "cli;input" TIMEOUT 120)

# ---- soils and rovers a scenario or --soil names ---------------------------------------------
add_test(NAME cli_soil_flag_typo COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--soil \"lete_snad\": unknown soil" "expected one of clayey_soil, dry_sand, hard, lete_sand" "or a path to a soil file"
  -- sim flat_soft --soil lete_snad ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/soil_flag_typo)
add_test(NAME cli_scenario_unknown_soil COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_unknown_soil.json: $.soil: value \"lete_snad\": unknown soil" "expected one of clayey_soil, dry_sand"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_unknown_soil.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/scenario_unknown_soil)
add_test(NAME cli_scenario_unknown_patch_soil COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_unknown_patch_soil.json: $.terrain.patches[1].soil: value \"dry_snad\": unknown soil" "expected one of clayey_soil, dry_sand"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_unknown_patch_soil.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/scenario_unknown_patch_soil)
add_test(NAME cli_scenario_missing_rover_file COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_missing_rover_file.json: $.rover: value \"no_such_rover.json\"" "no file ${ROVERLAB_CLI_BAD}/no_such_rover.json"
  "expected one of exomars, rocker_bogie, four_wheel"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_missing_rover_file.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/scenario_missing_rover_file)
# on/off settings of a soil model refuse 0.5
add_test(NAME cli_set_model_flag_half COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "soil model bekker_wong: --set rebound=0.5:" "expected 0 (off) or 1 (on)"
  -- sim flat_soft --set rebound=0.5 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/set_model_flag_half)
set_tests_properties(cli_soil_flag_typo cli_scenario_unknown_soil cli_scenario_unknown_patch_soil
  cli_scenario_missing_rover_file cli_set_model_flag_half
  PROPERTIES LABELS "cli;input" TIMEOUT 120)
# the help texts and the README agree on options and exit codes
foreach(c sim scenarios)
  add_test(NAME cli_help_readme_${c} COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/check_help_readme.sh
    $<TARGET_FILE:roverlab> ${CMAKE_SOURCE_DIR}/README.md ${c})
  set_tests_properties(cli_help_readme_${c} PROPERTIES LABELS "cli;input" TIMEOUT 60)
endforeach()

# bounded, interruptible runs: SIGINT and SIGTERM leave complete files ("interrupted", exit 1);
# a wall-clock limit ends a run "timeout" (exit 1); a duration beyond the bound is refused
foreach(sig INT TERM)
  add_test(NAME cli_sim_sig${sig} COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/check_sigint.sh
    $<TARGET_FILE:roverlab> ${CMAKE_BINARY_DIR}/cli_out/sig${sig} ${sig})
  set_tests_properties(cli_sim_sig${sig} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
add_test(NAME cli_sim_wall_limit COMMAND bash ${CMAKE_SOURCE_DIR}/tests/cli/check_sigint.sh
  $<TARGET_FILE:roverlab> ${CMAKE_BINARY_DIR}/cli_out/wall WALL)
add_test(NAME cli_sim_duration_bound COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--duration 1e9" "expected at most 7200 s"
  -- sim flat_hard --duration 1e9 --out ${CMAKE_BINARY_DIR}/cli_out/dur)
add_test(NAME cli_sim_dt_bound COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "time step 0.02 s" "expected at most 0.01172 s" "effective mass 9.53 kg in the rover's joints" "1e+05 N/m, 1.2 sqrt(m/k)"
  -- sim flat_hard --dt 0.02 --out ${CMAKE_BINARY_DIR}/cli_out/dt)
# the solver: a scenario's unknown one named at its JSON path, the flag's named with the flag
add_test(NAME cli_scenario_bad_solver COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "scenario_bad_solver.json: $.solver:" "\"exact\"" "expected direct or iterative"
  -- sim ${ROVERLAB_CLI_BAD}/scenario_bad_solver.json ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/bad_solver)
add_test(NAME cli_sim_bad_solver_flag COMMAND ${ROVERLAB_CLI_EXPECT} 2
  "--solver \"quick\"" "expected direct or iterative"
  -- sim flat_hard --solver quick --out ${CMAKE_BINARY_DIR}/cli_out/bad_solver_flag)
# a rover stuck at a wall says so: rocker_bogie against the 0.25 m step (1.9 radii) at mu 0.6,
# where the friction at the face cannot carry the wheel's load (at mu 1 the climb is a threshold
# that turns on the step: test_step.c)
add_test(NAME cli_stuck_at_wall COMMAND ${ROVERLAB_CLI_EXPECT} 0
  "rocker_bogie on plane_step: stuck (made" "wheel fl is against a wall (contact normal 90 deg from vertical)"
  -- sim plane_step --rover rocker_bogie --set mu=0.6 ${ROVERLAB_CLI_ASSETS} --out ${ROVERLAB_CLI_OUT}/stuck_at_wall)
