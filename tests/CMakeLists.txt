# physics and unit tests, one ctest case each
function(roverlab_test name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE roverlab_static)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/sim)
  target_compile_definitions(${name} PRIVATE ROVERLAB_ASSETS_BUILD="${ROVERLAB_ASSETS_BUILD}"
    ROVERLAB_PLUGINS_BUILD="${ROVERLAB_PLUGINS_BUILD}")
  target_compile_options(${name} PRIVATE ${ROVERLAB_WARNINGS} -Wno-missing-prototypes)
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/sim/stability.cmake)
# soil files (sim/soil_file.c); soil models and their plugin host (plugins/, terra/)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/soil.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/terra/terra.cmake)

roverlab_test(test_statics sim/test_statics.c)
add_test(NAME sim_static_equilibrium COMMAND test_statics)

roverlab_test(test_tipover sim/test_tipover.c)
add_test(NAME sim_tipover_exomars COMMAND test_tipover exomars)

roverlab_test(test_power sim/test_power.c)
add_test(NAME sim_power_slope COMMAND test_power)

# rover templates: designs built from one compiled file equal the rovers loaded for them
roverlab_test(test_template sim/test_template.c)
foreach(case fields run errors)
  add_test(NAME sim_rover_template_${case} COMMAND test_template ${case})
endforeach()

# two live runs stepped in turn: each its own ODE random state, each its solo numbers
roverlab_test(test_interleave sim/test_interleave.c)
add_test(NAME sim_runs_in_turn COMMAND test_interleave)

roverlab_test(test_determinism sim/test_determinism.c)
add_test(NAME sim_determinism COMMAND test_determinism)

# interposes malloc: not under the sanitizers, which own the allocator
if(NOT ROVERLAB_SANITIZE)
  roverlab_test(test_noalloc sim/test_noalloc.c)
  add_test(NAME sim_no_allocation_in_step COMMAND test_noalloc)
endif()

# soft soil in the dynamic simulation
roverlab_test(test_soft_soil sim/test_soft_soil.c)
add_dependencies(test_soft_soil rigid bekker_wong bekker_closed)
foreach(case wheelbed rest multipass volume slope park slope_sweep step_down_rest)
  add_test(NAME sim_soft_${case} COMMAND test_soft_soil ${case})
endforeach()

# the single-wheel model under skid and at high slip, the classic solution it keeps, the test
# bed's warnings (tests/sim/single_wheel_data.md: the published behaviour it is held to)
roverlab_test(test_wheel_model sim/test_wheel_model.c)
add_dependencies(test_wheel_model rigid bekker_wong bekker_closed)
foreach(case textbook locked skid scale peak warnings)
  add_test(NAME sim_wheel_model_${case} COMMAND test_wheel_model ${case})
  set_tests_properties(sim_wheel_model_${case} PROPERTIES LABELS soil)
endforeach()

# every default scenario with two rover families: no unstable run, no energy from nothing
roverlab_test(test_scenarios sim/test_scenarios.c)
add_dependencies(test_scenarios rigid bekker_wong bekker_closed)
add_test(NAME sim_default_scenarios_exomars COMMAND test_scenarios exomars)
add_test(NAME sim_default_scenarios_rocker_bogie COMMAND test_scenarios rocker_bogie)
add_test(NAME sim_elevation_model_scenario COMMAND test_scenarios dem)
add_test(NAME sim_initial_state COMMAND test_scenarios initial)

# a wheel against stones; contact states; soil volume with stones
roverlab_test(test_rock sim/test_rock.c)
add_dependencies(test_rock rigid bekker_wong bekker_closed)
add_test(NAME sim_wheel_vs_stone COMMAND test_rock stone)
add_test(NAME sim_contact_states COMMAND test_rock states)
add_test(NAME sim_soil_volume_with_stones COMMAND test_rock volume)

roverlab_test(test_step sim/test_step.c)
add_test(NAME sim_step_climbing COMMAND test_step)
roverlab_test(test_motor sim/test_motor.c)
add_test(NAME sim_motor_rows COMMAND test_motor)
roverlab_test(test_contact_rows sim/test_contact_rows.c)
add_test(NAME sim_contact_rows COMMAND test_contact_rows)
roverlab_test(test_tree_solve sim/test_tree_solve.c)
roverlab_test(test_treesolve sim/test_treesolve.c)
target_sources(test_treesolve PRIVATE sim/treesolve_scalar.c) # the solve without vectors
add_test(NAME sim_treesolve COMMAND test_treesolve)
roverlab_test(test_grid_tops sim/test_grid_tops.c)
add_dependencies(test_grid_tops rigid bekker_wong bekker_closed)
add_test(NAME sim_grid_tops COMMAND test_grid_tops)
roverlab_test(test_wheel_modes sim/test_wheel_modes.c)
add_test(NAME sim_wheel_modes COMMAND test_wheel_modes)
roverlab_test(test_design_steps sim/test_design_steps.c)
target_link_libraries(test_design_steps PRIVATE roverlab_optim)
add_dependencies(test_design_steps rigid)
add_test(NAME sim_design_steps COMMAND test_design_steps)
set_tests_properties(sim_design_steps PROPERTIES LABELS scenario)
add_test(NAME sim_tree_solve COMMAND test_tree_solve)

# the executable on bad input, and a program built against the installed library
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/cli.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/install/install.cmake)

# a wheel rolling into the rut or imprint of the wheel ahead keeps its support
roverlab_test(test_rut sim/test_rut.c)
add_dependencies(test_rut rigid bekker_wong bekker_closed)
add_test(NAME sim_rut_entry_support_exomars COMMAND test_rut exomars)
add_test(NAME sim_rut_entry_support_rocker_bogie COMMAND test_rut rocker_bogie)
# figures: the plot module and roverlab plot
include(${CMAKE_CURRENT_SOURCE_DIR}/plot/plot.cmake)

# the time step against the instability checks: every default scenario at half the default
# step, the default, the rover's bound and beyond it agrees with the half step or ends unstable
roverlab_test(test_dt_sweep sim/test_dt_sweep.c)
add_dependencies(test_dt_sweep rigid bekker_wong bekker_closed)
foreach(rover exomars rocker_bogie)
  add_test(NAME sim_dt_sweep_${rover} COMMAND test_dt_sweep ${rover})
  set_tests_properties(sim_dt_sweep_${rover} PROPERTIES LABELS scenario TIMEOUT 600)
endforeach()

# converged defaults on soft ground: half the step, twice the iterations, half the grid cell
roverlab_test(test_convergence sim/test_convergence.c)
add_dependencies(test_convergence rigid bekker_wong bekker_closed)
add_test(NAME sim_convergence_soft COMMAND test_convergence)
set_tests_properties(sim_convergence_soft PROPERTIES LABELS scenario TIMEOUT 600)
# the design search
include(${CMAKE_CURRENT_SOURCE_DIR}/optim/optim.cmake)
# the render module: frames, the CLI, video, bad input
include(${CMAKE_CURRENT_SOURCE_DIR}/render/render.cmake)
# roverlab report: the page in headless Chromium, bad input
include(${CMAKE_CURRENT_SOURCE_DIR}/report/report.cmake)

# white-box tests: they check the run's, the rover's and the soil set's internal state (ODE
# bodies, wheel-contact states, the soil table) or set scenario fields no caller may (the grid
# cell, the solver iterations, steps beyond the file's bound), so they see sim's private
# headers (test_grid_tops: the run's grid); the other tests of sim use its public headers only
foreach(t test_interleave test_noalloc test_power test_rock test_scenarios
          test_soft_soil test_soil_load test_soil_soak test_statics test_step test_template
          test_tipover test_wheel_model test_convergence test_dt_sweep test_motor
          test_contact_rows test_tree_solve test_treesolve test_design_steps test_wheel_modes
          test_grid_tops)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE roverlab_sim_internal)
  endif()
endforeach()

# each installed header compiles alone, with the public include folders only
set(ROVERLAB_HEADER_CHECKS)
foreach(h sim view wheelbed terra soil_plugin plugin_host heightfield relief stones)
  set(src ${CMAKE_CURRENT_BINARY_DIR}/header_check_${h}.c)
  file(GENERATE OUTPUT ${src} CONTENT "#include \"${h}.h\"\n#include \"${h}.h\"\nint header_check_${h}(void);\nint header_check_${h}(void) { return 0; }\n")
  list(APPEND ROVERLAB_HEADER_CHECKS ${src})
endforeach()
add_library(roverlab_header_check OBJECT ${ROVERLAB_HEADER_CHECKS})
target_include_directories(roverlab_header_check PRIVATE $<TARGET_PROPERTY:roverlab_static,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(roverlab_header_check PRIVATE ${ROVERLAB_WARNINGS})
