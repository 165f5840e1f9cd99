# soil files (sim/soil_file.c, assets/soils), included from tests/CMakeLists.txt;
# paths are relative to tests/ (CMAKE_CURRENT_SOURCE_DIR there)
roverlab_test(test_soil_load sim/test_soil_load.c)
add_test(NAME sim_soil_files COMMAND test_soil_load)

# every soil of assets/soils under exomars on flat_soft for 60 s: finite forces and chassis
# position after every step, never unstable, no storm of degenerate-slice warnings
roverlab_test(test_soil_soak sim/test_soil_soak.c)
add_dependencies(test_soil_soak rigid bekker_wong bekker_closed)
add_test(NAME sim_soil_no_nan_60s COMMAND test_soil_soak)
set_tests_properties(sim_soil_no_nan_60s PROPERTIES LABELS soil TIMEOUT 120)

# case assembly (sim/case.c): the overrides' split, the caller's values, the checks
roverlab_test(test_case sim/test_case.c)
add_dependencies(test_case rigid bekker_wong bekker_closed)
add_test(NAME sim_case_assembly COMMAND test_case)

# the loaders' status codes beside their messages
roverlab_test(test_status sim/test_status.c)
add_dependencies(test_status rigid bekker_wong bekker_closed)
add_test(NAME sim_status_codes COMMAND test_status)

# the scenario's numbers through its checked setters
roverlab_test(test_scenario_set sim/test_scenario_set.c)
add_test(NAME sim_scenario_setters COMMAND test_scenario_set)
