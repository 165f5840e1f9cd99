# the design search: knows designs, objectives and constraints, evaluates through an
# evaluator (optim.h); reads files with sim's JSON helpers
add_library(roverlab_optim STATIC
  rng.c hypervolume.c nsga2.c nsga3.c benchmarks.c problem.c pool.c archive.c search.c rover_eval.c map.c seed.c sensitivity.c)
target_include_directories(roverlab_optim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roverlab_optim PUBLIC roverlab_static ${M_LIB} PRIVATE roverlab_sim_internal)
target_compile_options(roverlab_optim PRIVATE ${ROVERLAB_WARNINGS})
# least squares for the sensitivity (sensitivity.c): LAPACK's dgels (top CMakeLists.txt)
target_link_libraries(roverlab_optim PRIVATE PkgConfig::LAPACK)

# MPI master/worker when Open MPI is there (Debian: libopenmpi-dev, openmpi-bin)
pkg_check_modules(OMPI QUIET IMPORTED_TARGET ompi-c)
option(ROVERLAB_MPI "MPI master/worker evaluation in roverlab optimize (needs ompi-c)" ${OMPI_FOUND})
if(ROVERLAB_MPI)
  if(NOT OMPI_FOUND)
    message(FATAL_ERROR "ROVERLAB_MPI is ON but pkg-config finds no ompi-c (install libopenmpi-dev)")
  endif()
  target_sources(roverlab_optim PRIVATE mpi.c)
  target_compile_definitions(roverlab_optim PUBLIC ROVERLAB_HAVE_MPI=1)
  target_link_libraries(roverlab_optim PUBLIC PkgConfig::OMPI)
  find_program(ROVERLAB_MPIRUN mpirun)
endif()
