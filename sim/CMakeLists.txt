add_library(roverlab_sim OBJECT
  params.c json_read.c soil_file.c soil_set.c soil_contact.c wheelbed.c massmodel.c rover_load.c rover_template.c scenario.c stability.c health.c quantile.c run.c run_world.c run_terrain.c run_control.c run_contacts.c run_solve.c treesolve.c wheel_modes.c run_wheels.c run_stability.c run_telemetry.c run_metrics.c metrics.c terrain_out.c view.c case.c path.c status.c)
# public headers in include/ (sim.h, view.h, wheelbed.h); the rest of the folder is private
target_include_directories(roverlab_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${MATHEVAL_INCLUDE})
target_link_libraries(roverlab_sim PUBLIC roverlab_terra PkgConfig::ODE PkgConfig::CJSON PkgConfig::LAPACK)
target_compile_options(roverlab_sim PRIVATE ${ROVERLAB_WARNINGS} ${ROVERLAB_FAST})

# the modules as one static library for the executable, tests and benchmarks
add_library(roverlab_static STATIC $<TARGET_OBJECTS:roverlab_terra> $<TARGET_OBJECTS:roverlab_sim>)
target_include_directories(roverlab_static PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_SOURCE_DIR}/terra)
target_link_libraries(roverlab_static PUBLIC PkgConfig::ODE PkgConfig::CJSON PkgConfig::LAPACK PkgConfig::PNG ${MATHEVAL_LIB} ${QHULL_R_LIB} ${M_LIB} ${CMAKE_DL_LIBS})

# the module's private headers, for the white-box tests that check its internal state and for
# the optimizer's problem files, which share the rover files' validated JSON reader
add_library(roverlab_sim_internal INTERFACE)
target_include_directories(roverlab_sim_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
  ${MATHEVAL_INCLUDE})
