cmake_minimum_required(VERSION 3.20)
project(roverlab VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "build type" FORCE)
endif()

option(ROVERLAB_TESTS "build the test suite" ON)
option(ROVERLAB_BENCH "build the benchmarks" ON)
option(ROVERLAB_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROVERLAB_WERROR "treat warnings as errors" OFF)
option(ROVERLAB_FUZZ "build the libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)
# POSIX and M_PI under strict C11
add_compile_definitions(_DEFAULT_SOURCE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
# dense linear algebra: LAPACK from OpenBLAS (Debian: libopenblas-dev and liblapacke-dev), for
# the wheels' effective mass in sim/ and the sensitivity's least squares in optim/
pkg_check_modules(LAPACK REQUIRED IMPORTED_TARGET openblas lapacke)
find_library(MATHEVAL_LIB matheval REQUIRED)
find_library(QHULL_R_LIB qhull_r REQUIRED)
find_path(MATHEVAL_INCLUDE matheval.h REQUIRED)
find_library(M_LIB m)

set(ROVERLAB_WARNINGS -Wall -Wextra -Wshadow -Wmissing-prototypes -Wstrict-prototypes
    -Wpointer-arith -Wformat=2 -Wundef)
if(ROVERLAB_WERROR)
  list(APPEND ROVERLAB_WARNINGS -Werror)
endif()
# math functions need not set errno (nothing reads it): sqrt is one instruction, not a call
# guarded for a negative argument. The simulation's modules (sim, terra) build at -O3 when
# optimised: an evaluation of exomars_robust in 0.96 of the instructions and time of -O2.
# Neither changes a number (no reassociation, no fused multiply-add: C11 keeps a * b + c two
# roundings)
add_compile_options(-fno-math-errno)
set(ROVERLAB_FAST $<$<CONFIG:RelWithDebInfo,Release>:-O3>)
if(ROVERLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# the data folder the executable finds its default assets in (overridable by ROVERLAB_ASSETS)
set(ROVERLAB_ASSETS_BUILD "${CMAKE_SOURCE_DIR}/assets")
set(ROVERLAB_ASSETS_INSTALL "${CMAKE_INSTALL_FULL_DATADIR}/roverlab/assets")
# the folders the soil-contact plugins are found in (ROVERLAB_PLUGIN_PATH is searched first)
set(ROVERLAB_PLUGINS_BUILD "${CMAKE_BINARY_DIR}/plugins")
set(ROVERLAB_PLUGINS_INSTALL "${CMAKE_INSTALL_FULL_LIBDIR}/roverlab/plugins")

add_subdirectory(terra)
add_subdirectory(sim)
add_subdirectory(plugins)
add_subdirectory(plot)
add_subdirectory(optim)
add_subdirectory(render)

# one library holding every module, for users' own programs
add_library(roverlab_shared SHARED $<TARGET_OBJECTS:roverlab_terra> $<TARGET_OBJECTS:roverlab_sim>)
set_target_properties(roverlab_shared PROPERTIES OUTPUT_NAME roverlab
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(roverlab_shared PRIVATE PkgConfig::LAPACK PkgConfig::ODE PkgConfig::CJSON PkgConfig::PNG ${MATHEVAL_LIB} ${QHULL_R_LIB} ${M_LIB} ${CMAKE_DL_LIBS})

add_subdirectory(cli)
if(ROVERLAB_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROVERLAB_BENCH)
  add_subdirectory(bench)
endif()

# install: library, public headers, pkg-config file, default assets
install(TARGETS roverlab_shared LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS roverlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES terra/terra.h terra/soil_plugin.h terra/plugin_host.h terra/heightfield.h terra/relief.h terra/stones.h sim/include/sim.h sim/include/view.h sim/include/wheelbed.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/roverlab)
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/roverlab/assets)
file(RELATIVE_PATH ROVERLAB_PC_REL_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(cmake/roverlab.pc.in ${CMAKE_BINARY_DIR}/roverlab.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/roverlab.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
