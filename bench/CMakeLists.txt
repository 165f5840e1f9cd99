add_executable(bench_sim bench_sim.c)
target_link_libraries(bench_sim PRIVATE roverlab_static)
target_include_directories(bench_sim PRIVATE ${CMAKE_SOURCE_DIR}/sim)
target_compile_definitions(bench_sim PRIVATE ROVERLAB_ASSETS_BUILD="${ROVERLAB_ASSETS_BUILD}")
target_compile_options(bench_sim PRIVATE ${ROVERLAB_WARNINGS})

add_executable(bench_soil bench_soil.c)
target_link_libraries(bench_soil PRIVATE roverlab_static)
target_include_directories(bench_soil PRIVATE ${CMAKE_SOURCE_DIR}/sim)
target_compile_definitions(bench_soil PRIVATE ROVERLAB_ASSETS_BUILD="${ROVERLAB_ASSETS_BUILD}"
  ROVERLAB_PLUGINS_BUILD="${ROVERLAB_PLUGINS_BUILD}")
target_compile_options(bench_soil PRIVATE ${ROVERLAB_WARNINGS})
add_dependencies(bench_soil rigid bekker_wong bekker_closed)

add_executable(bench_scenarios bench_scenarios.c)
target_link_libraries(bench_scenarios PRIVATE roverlab_static)
target_include_directories(bench_scenarios PRIVATE ${CMAKE_SOURCE_DIR}/sim)
target_compile_definitions(bench_scenarios PRIVATE ROVERLAB_ASSETS_BUILD="${ROVERLAB_ASSETS_BUILD}"
  ROVERLAB_PLUGINS_BUILD="${ROVERLAB_PLUGINS_BUILD}")
target_compile_options(bench_scenarios PRIVATE ${ROVERLAB_WARNINGS})
add_dependencies(bench_scenarios rigid bekker_wong bekker_closed)
