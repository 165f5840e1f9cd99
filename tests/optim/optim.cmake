# optim.cmake - the design search (optim/), included from tests/CMakeLists.txt: its parts
# against hand-computed values, whole searches on the benchmarks, failures, resume, and the
# command on good and bad problem files.
function(roverlab_optim_test name src)
  roverlab_test(${name} ${src})
  target_link_libraries(${name} PRIVATE roverlab_optim)
endfunction()

roverlab_optim_test(test_optim_units ${CMAKE_CURRENT_SOURCE_DIR}/optim/test_optim_units.c)
add_test(NAME optim_units COMMAND test_optim_units)

set(ROVERLAB_OPTIM_OUT ${CMAKE_BINARY_DIR}/optim_out)
file(MAKE_DIRECTORY ${ROVERLAB_OPTIM_OUT})
roverlab_optim_test(test_optim_search ${CMAKE_CURRENT_SOURCE_DIR}/optim/test_optim_search.c)
foreach(case zdt1 zdt2 tnk dtlz2 many minmax faults resume resume0 stop signature)
  add_test(NAME optim_${case} COMMAND test_optim_search ${ROVERLAB_OPTIM_OUT} ${case})
  set_tests_properties(optim_${case} PROPERTIES LABELS optim TIMEOUT 60)
endforeach()

# seeding from a map: generation 0 holds the map's front; resume after kill -9 with seeding
roverlab_optim_test(test_optim_seed ${CMAKE_CURRENT_SOURCE_DIR}/optim/test_optim_seed.c)
foreach(case front resume)
  add_test(NAME optim_seed_${case} COMMAND test_optim_seed ${ROVERLAB_OPTIM_OUT} ${case})
  set_tests_properties(optim_seed_${case} PROPERTIES LABELS optim TIMEOUT 60)
endforeach()
# through the commands: map, then a seeded optimize with --jobs 1 and 2, and --seed-map
add_test(NAME optim_seed_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optim/check_seed.sh
  $<TARGET_FILE:roverlab> ${ROVERLAB_OPTIM_OUT}/seed_cli)
set_tests_properties(optim_seed_cli PROPERTIES LABELS optim TIMEOUT 60)

# the command: the same pareto.csv with 1 and 2 worker processes, and a search extended by
# --resume equal to one run with the larger budget
add_test(NAME optim_cli_jobs_identical COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optim/check_optimize.sh
  $<TARGET_FILE:roverlab> ${ROVERLAB_OPTIM_OUT}/cli_jobs jobs ${CMAKE_SOURCE_DIR}/assets)
add_test(NAME optim_cli_resume_extends COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optim/check_optimize.sh
  $<TARGET_FILE:roverlab> ${ROVERLAB_OPTIM_OUT}/cli_resume resume ${CMAKE_SOURCE_DIR}/assets)
set_tests_properties(optim_cli_jobs_identical optim_cli_resume_extends PROPERTIES LABELS optim TIMEOUT 60)
# master/worker over MPI, 3 ranks on this machine (built when Open MPI is found)
if(ROVERLAB_MPI AND ROVERLAB_MPIRUN)
  add_test(NAME optim_mpi_identical COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optim/check_optimize.sh
    $<TARGET_FILE:roverlab> ${ROVERLAB_OPTIM_OUT}/mpi mpi ${CMAKE_SOURCE_DIR}/assets ${ROVERLAB_MPIRUN})
  set_tests_properties(optim_mpi_identical PROPERTIES LABELS optim TIMEOUT 120)
endif()

# ---- bad problem files and flags: exit code 2 and one message naming the file, the JSON
# path, the value and what was expected (tests/cli/expect_error.sh) ----
set(ROVERLAB_OPTIM_BAD ${CMAKE_CURRENT_SOURCE_DIR}/optim/bad)
set(ROVERLAB_OPTIM_EXPECT bash ${CMAKE_SOURCE_DIR}/tests/cli/expect_error.sh $<TARGET_FILE:roverlab>)
function(roverlab_optim_bad name file)
  add_test(NAME optim_bad_${name} COMMAND ${ROVERLAB_OPTIM_EXPECT} 2 ${ARGN}
    -- optimize ${ROVERLAB_OPTIM_BAD}/${file} --assets ${CMAKE_SOURCE_DIR}/assets --out ${ROVERLAB_OPTIM_OUT}/bad_${name})
  set_tests_properties(optim_bad_${name} PROPERTIES LABELS optim)
endfunction()
roverlab_optim_bad(unknown_key problem_unknown_key.json
  "problem_unknown_key.json: $.algorithm.populaton:" "unknown key \"populaton\"" "expected one of method, population")
roverlab_optim_bad(inverted_bounds problem_inverted_bounds.json
  "problem_inverted_bounds.json: $.variables[0]:" "min 0.3, max 0.1" "expected min < max")
roverlab_optim_bad(bad_sense problem_bad_sense.json
  "problem_bad_sense.json: $.objectives[1].sense:" "value \"maximize\"" "expected \"min\" or \"max\"")
roverlab_optim_bad(unknown_benchmark problem_unknown_benchmark.json
  "problem_unknown_benchmark.json: $.benchmark:" "value \"zdt7\"" "expected \"zdt1\", \"zdt2\", \"zdt3\", \"dtlz2\" or \"tnk\"")
roverlab_optim_bad(choice_without_values problem_choice_without_values.json
  "problem_choice_without_values.json: $.variables[1].values:" "missing required field" "expected an array of the choice's values")
# choices: the "choice" form, the soil and rover variables
roverlab_optim_bad(choice_soil_continuous problem_choice_soil_continuous.json
  "problem_choice_soil_continuous.json: $.variables[1].name:" "value \"soil\" on a continuous variable" "expected a choice of soils")
roverlab_optim_bad(choice_and_values problem_choice_and_values.json
  "problem_choice_and_values.json: $.variables[1]:" "both \"choice\" and \"values\"" "expected one of them")
roverlab_optim_bad(choice_typed_integer problem_choice_typed_integer.json
  "problem_choice_typed_integer.json: $.variables[1].type:" "value \"integer\" with \"choice\"" "expected no type, or \"choice\"")
roverlab_optim_bad(choice_one_value problem_choice_one_value.json
  "problem_choice_one_value.json: $.variables[1].choice:" "an array of 1 values" "expected at least two")
roverlab_optim_bad(choice_unknown_soil problem_choice_unknown_soil.json
  "problem_choice_unknown_soil.json: $.variables[1].choice[1]:" "value \"no_such_soil\": unknown soil" "expected one of clayey_soil")
roverlab_optim_bad(choice_unknown_rover problem_choice_unknown_rover.json
  "problem_choice_unknown_rover.json: $.variables[0].choice[1]:" "value \"no_such_rover\": unknown rover family" "expected one of exomars")
roverlab_optim_bad(choice_case_soil problem_choice_case_soil.json
  "problem_choice_case_soil.json: $.cases[1].soil:" "value \"dry_sand\" while $.variables[1] chooses the soil" "expected one or the other")
roverlab_optim_bad(choice_rover_not_listed problem_choice_rover_not_listed.json
  "problem_choice_rover_not_listed.json: $.rover:" "value \"four_wheel\" while $.variables[0] chooses the rover" "expected one of its values (\"exomars\", \"rocker_bogie\")")
roverlab_optim_bad(choice_names_for_parameter problem_choice_names_for_parameter.json
  "problem_choice_names_for_parameter.json: $.variables[0].choice[0]:" "value \"small\"" "expected a number (the value of rover parameter wheel_radius")
roverlab_optim_bad(quantile_without_q problem_quantile_without_q.json
  "problem_quantile_without_q.json: $.objectives[0].q:" "missing required field" "expected a number in [0, 1]")
roverlab_optim_bad(odd_population problem_odd_population.json
  "problem_odd_population.json: $.algorithm.population:" "value 51" "expected an even number")
roverlab_optim_bad(minmax_without_good problem_minmax_without_good.json
  "problem_minmax_without_good.json: $.objectives[1]:" "without good and bad" "expected both for \"method\": \"minmax\"")
roverlab_optim_bad(bad_op problem_bad_op.json
  "problem_bad_op.json: $.constraints[1].op:" "value \"=>\"" "expected \">=\" or \"<=\"")
roverlab_optim_bad(negative_dt problem_negative_dt.json
  "problem_negative_dt.json: $.cases[1].dt_s:" "value -0.005" "expected a positive number in s")
roverlab_optim_bad(large_dt problem_large_dt.json
  "problem_large_dt.json: $.cases[1].dt_s:" "value 0.2" "expected a time step of at most 0.05 s")
roverlab_optim_bad(no_rover problem_no_rover.json
  "problem_no_rover.json: $.rover:" "missing required field" "or a \"benchmark\"")
roverlab_optim_bad(duplicate_variable problem_duplicate_variable.json
  "problem_duplicate_variable.json: $.variables[1].name:" "value \"wheel_radius\"" "expected a name no other variable has")
roverlab_optim_bad(wrong_type problem_wrong_type.json
  "problem_wrong_type.json: $.algorithm.evaluations:" "value \"many\"" "expected a whole number from 4 to 1000000000")
add_test(NAME optim_bad_missing_file COMMAND ${ROVERLAB_OPTIM_EXPECT} 2
  "no_such_problem.json: $:" "cannot open the file" "expected a readable JSON file"
  -- optimize ${ROVERLAB_OPTIM_BAD}/no_such_problem.json --out ${ROVERLAB_OPTIM_OUT}/bad_missing_file)
add_test(NAME optim_bad_unknown_problem COMMAND ${ROVERLAB_OPTIM_EXPECT} 2
  "unknown problem \"zdt9\"" "expected a file in"
  -- optimize zdt9 --assets ${CMAKE_SOURCE_DIR}/assets --out ${ROVERLAB_OPTIM_OUT}/bad_unknown_problem)
add_test(NAME optim_bad_evaluations_flag COMMAND ${ROVERLAB_OPTIM_EXPECT} 2
  "--evaluations 50:" "expected at least the population (100)"
  -- optimize zdt1 --evaluations 50 --assets ${CMAKE_SOURCE_DIR}/assets --out ${ROVERLAB_OPTIM_OUT}/bad_evaluations_flag)
add_test(NAME optim_bad_jobs_flag COMMAND ${ROVERLAB_OPTIM_EXPECT} 2
  "--jobs \"two\"" "expected a whole number from 1"
  -- optimize zdt1 --jobs two --assets ${CMAKE_SOURCE_DIR}/assets --out ${ROVERLAB_OPTIM_OUT}/bad_jobs_flag)
add_test(NAME optim_bad_resume_nothing COMMAND ${ROVERLAB_OPTIM_EXPECT} 2
  "checkpoint.json: cannot open" "expected the folder of an interrupted search"
  -- optimize zdt1 --resume --assets ${CMAKE_SOURCE_DIR}/assets --out ${ROVERLAB_OPTIM_OUT}/bad_resume_nothing)
set_tests_properties(optim_bad_missing_file optim_bad_unknown_problem optim_bad_evaluations_flag
  optim_bad_jobs_flag optim_bad_resume_nothing PROPERTIES LABELS optim)

# ---- seeding from a map: a missing map, a missing column, a variable not in the problem, a
# value outside the bounds, a bad share (files in tests/optim/seed)
set(ROVERLAB_OPTIM_SEED ${CMAKE_CURRENT_SOURCE_DIR}/optim/seed)
function(roverlab_optim_seed_bad name file)
  add_test(NAME optim_seed_bad_${name} COMMAND ${ROVERLAB_OPTIM_EXPECT} 2 ${ARGN}
    -- optimize ${ROVERLAB_OPTIM_SEED}/${file} --out ${ROVERLAB_OPTIM_OUT}/seed_bad_${name})
  set_tests_properties(optim_seed_bad_${name} PROPERTIES LABELS optim)
endfunction()
roverlab_optim_seed_bad(missing_file problem_seed_missing_file.json
  "problem_seed_missing_file.json: $.seed.map: cannot open" "seed/nosuch/map.csv" "expected a map.csv")
roverlab_optim_seed_bad(missing_column problem_seed_missing_column.json
  "map_no_feasible_column.csv: line 1:" "column \"feasible\" missing" "expected a map.csv")
roverlab_optim_seed_bad(missing_objective problem_seed_missing_objective.json
  "map_no_f2.csv: line 1:" "column \"f2\" missing" "expected the problem's objective columns (f1, f2)")
roverlab_optim_seed_bad(unknown_variable problem_seed_unknown_variable.json
  "map_unknown_variable.csv: line 1, column 2:" "mapped variable \"y9\" is not in the problem" "expected one of its variables (x1, x2")
roverlab_optim_seed_bad(out_of_bounds problem_seed_out_of_bounds.json
  "map_out_of_bounds.csv: line 3, column 1 (x1):" "value \"1.5\"" "expected a number from 0 to 1")
roverlab_optim_seed_bad(bad_share problem_seed_bad_share.json
  "problem_seed_bad_share.json: $.seed.share:" "value 1.5" "expected a number in (0, 1]")
add_test(NAME optim_seed_bad_flag COMMAND ${ROVERLAB_OPTIM_EXPECT} 2
  "--seed-map \"${ROVERLAB_OPTIM_SEED}/nosuch.csv\": cannot open the file" "expected a map.csv"
  -- optimize zdt1 --seed-map ${ROVERLAB_OPTIM_SEED}/nosuch.csv --assets ${CMAKE_SOURCE_DIR}/assets
  --out ${ROVERLAB_OPTIM_OUT}/seed_bad_flag)
set_tests_properties(optim_seed_bad_flag PROPERTIES LABELS optim)

# ---- rover problems: bad files name the file, the JSON path, the value and what was expected
roverlab_optim_bad(unknown_variable problem_unknown_variable.json
  "problem_unknown_variable.json: $.variables[1].name:" "value \"wheel_radiuz\"" "expected a parameter of rover family exomars")
roverlab_optim_bad(variable_bounds problem_variable_bounds.json
  "problem_variable_bounds.json: $.variables[0].max:" "value 0.6" "expected a value from 0.05 to 0.5 m")
roverlab_optim_bad(unknown_metric problem_unknown_metric.json
  "problem_unknown_metric.json: $.objectives[1].metric:" "value \"avg_powr_W\"" "expected one of mass_kg, avg_power_W")
roverlab_optim_bad(unknown_scenario problem_unknown_scenario.json
  "problem_unknown_scenario.json: $.cases[1].scenario:" "unknown scenario \"moon_crater\"" "expected a file in")
roverlab_optim_bad(unknown_case_set problem_unknown_case_set.json
  "problem_unknown_case_set.json: $.cases[0].set: nosuch=1:" "unknown parameter \"nosuch\"" "expected one of the parameters of scenario flat_soft")
roverlab_optim_bad(unknown_rover problem_unknown_rover.json
  "problem_unknown_rover.json: $.rover:" "value \"curiosity\"" "expected one of exomars")
add_test(NAME optim_bad_map_missing COMMAND ${ROVERLAB_OPTIM_EXPECT} 2
  "problem_unknown_variable.json: $.map:" "missing" "expected {\"variables\""
  -- map ${ROVERLAB_OPTIM_BAD}/problem_unknown_variable.json --assets ${CMAKE_SOURCE_DIR}/assets --out ${ROVERLAB_OPTIM_OUT}/bad_map_missing)
set_tests_properties(optim_bad_map_missing PROPERTIES LABELS optim)

# ---- rover problems end to end (tests/optim/check_rover.sh)
foreach(case demo jobs tipping map choices resume_changed)
  add_test(NAME optim_rover_${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optim/check_rover.sh
    $<TARGET_FILE:roverlab> ${ROVERLAB_OPTIM_OUT}/rover_${case} ${case} ${CMAKE_SOURCE_DIR}/assets
    ${CMAKE_CURRENT_SOURCE_DIR}/optim/rover)
  set_tests_properties(optim_rover_${case} PROPERTIES LABELS optim TIMEOUT 120)
endforeach()
if(ROVERLAB_MPI AND ROVERLAB_MPIRUN)
  add_test(NAME optim_rover_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optim/check_rover.sh
    $<TARGET_FILE:roverlab> ${ROVERLAB_OPTIM_OUT}/rover_mpi mpi ${CMAKE_SOURCE_DIR}/assets
    ${CMAKE_CURRENT_SOURCE_DIR}/optim/rover ${ROVERLAB_MPIRUN})
  set_tests_properties(optim_rover_mpi PROPERTIES LABELS optim TIMEOUT 120)
endif()

# ---- the local sensitivity: closed-form gradients (linear, quadratic, ZDT1), failures; the
# command on benchmark designs and on bad --design inputs (exit 2, the file, row and column)
roverlab_optim_test(test_optim_sensitivity ${CMAKE_CURRENT_SOURCE_DIR}/optim/test_optim_sensitivity.c)
add_test(NAME optim_sensitivity_units COMMAND test_optim_sensitivity)
add_test(NAME optim_sensitivity_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optim/check_sensitivity.sh
  $<TARGET_FILE:roverlab> ${ROVERLAB_OPTIM_OUT}/sensitivity ${CMAKE_SOURCE_DIR}/assets
  ${CMAKE_CURRENT_SOURCE_DIR}/optim/sens)
set_tests_properties(optim_sensitivity_units optim_sensitivity_cli PROPERTIES LABELS optim TIMEOUT 60)
set(ROVERLAB_SENS_FIX ${CMAKE_CURRENT_SOURCE_DIR}/optim/sens)
function(roverlab_sens_bad name design)
  add_test(NAME optim_sensitivity_bad_${name} COMMAND ${ROVERLAB_OPTIM_EXPECT} 2 ${ARGN}
    -- sensitivity tnk --design ${design} --assets ${CMAKE_SOURCE_DIR}/assets --jobs 1
    --out ${ROVERLAB_OPTIM_OUT}/sensitivity_bad_${name}.csv)
  set_tests_properties(optim_sensitivity_bad_${name} PROPERTIES LABELS optim)
endfunction()
# scenario parameters of a problem that no case has, whose bounds miss the case's value, or
# that have no bounds anywhere
foreach(case unknown outside no_bounds)
  set(msg_unknown "$.scenario_parameters[0].name:" "value \"step_height\": no case's scenario has it" "expected a scenario parameter (climb: slope_deg)")
  set(msg_outside "$.scenario_parameters[0]:" "\"slope_deg\" is 10 in case climb" "expected bounds that hold it (min 12, max 25)")
  set(msg_no_bounds "$.scenario_parameters[0]:" "\"slope_deg\" without min and max" "expected min and max")
  add_test(NAME optim_sensitivity_bad_scenario_${case} COMMAND ${ROVERLAB_OPTIM_EXPECT} 2
    "problem_scenario_${case}.json: " ${msg_${case}}
    -- sensitivity ${CMAKE_CURRENT_SOURCE_DIR}/optim/sens/problem_scenario_${case}.json
    --design ${CMAKE_CURRENT_SOURCE_DIR}/optim/sens/design_scenario.csv:1
    --assets ${CMAKE_SOURCE_DIR}/assets --jobs 1 --out ${ROVERLAB_OPTIM_OUT}/sensitivity_bad_scenario.csv)
  set_tests_properties(optim_sensitivity_bad_scenario_${case} PROPERTIES LABELS optim)
endforeach()
roverlab_sens_bad(no_row ${ROVERLAB_SENS_FIX}/design_tnk.csv
  "--design \"" "design_tnk.csv\": expected FILE:ROW" "a data row from 1")
roverlab_sens_bad(row_zero ${ROVERLAB_SENS_FIX}/design_tnk.csv:0
  "design_tnk.csv:0\": expected FILE:ROW")
roverlab_sens_bad(row_text ${ROVERLAB_SENS_FIX}/design_tnk.csv:first
  "design_tnk.csv:first\": expected FILE:ROW")
roverlab_sens_bad(row_out_of_range ${ROVERLAB_SENS_FIX}/design_tnk.csv:3
  "design_tnk.csv: row 3: out of range" "expected a row from 1 to 2")
roverlab_sens_bad(missing_file ${ROVERLAB_SENS_FIX}/no_such.csv:1
  "no_such.csv: cannot open the file" "expected a pareto.csv or evaluations.csv")
roverlab_sens_bad(missing_column ${ROVERLAB_SENS_FIX}/design_missing_column.csv:1
  "design_missing_column.csv: no column \"x2\"" "of problem tnk")
roverlab_sens_bad(bad_value ${ROVERLAB_SENS_FIX}/design_bad_value.csv:1
  "design_bad_value.csv: row 1, column \"x2\": value \"abc\"" "expected a number from 0 to 3.14")
roverlab_sens_bad(out_of_bounds ${ROVERLAB_SENS_FIX}/design_bad_value.csv:2
  "design_bad_value.csv: row 2, column \"x2\": value \"4.5\"" "expected a number from 0 to 3.14")

# under the sanitizers: optimize and map end by drawing their figures, and fontconfig keeps the
# patterns cairo resolves fonts with until the process ends (tests/plot/lsan.supp); nothing of
# roverlab's is suppressed
if(ROVERLAB_SANITIZE)
  get_property(ROVERLAB_OPTIM_TESTS DIRECTORY PROPERTY TESTS)
  list(FILTER ROVERLAB_OPTIM_TESTS INCLUDE REGEX "^optim_(cli|rover|mpi|seed_cli|sensitivity_cli)")
  set_tests_properties(${ROVERLAB_OPTIM_TESTS} PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/plot/lsan.supp:print_suppressions=0")
endif()
