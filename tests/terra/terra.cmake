# terra.cmake - soil-contact models and their plugin host (plugins/, terra/plugin_host.c).
# Included from tests/CMakeLists.txt. The tests load the built plugins from
# ROVERLAB_PLUGINS_BUILD, so each depends on the plugin targets.
set(ROVERLAB_TEST_PLUGINS rigid bekker_wong bekker_closed)

# REFERENCES.md Part C through the plugins' own code
roverlab_test(test_partc ${CMAKE_CURRENT_SOURCE_DIR}/terra/test_partc.c)
add_dependencies(test_partc ${ROVERLAB_TEST_PLUGINS})
add_test(NAME terra_partc_bekker_wong COMMAND test_partc)
set_tests_properties(terra_partc_bekker_wong PROPERTIES LABELS terra)

# a plugin of the next ABI version, in a folder of its own (never the normal plugin folder)
set(ROVERLAB_BAD_PLUGINS ${CMAKE_CURRENT_BINARY_DIR}/bad_plugins)
add_library(roverlab_bad_abi_plugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/terra/bad_abi_plugin.c)
set_target_properties(roverlab_bad_abi_plugin PROPERTIES PREFIX "" OUTPUT_NAME bad_abi
  LIBRARY_OUTPUT_DIRECTORY ${ROVERLAB_BAD_PLUGINS})
target_include_directories(roverlab_bad_abi_plugin PRIVATE ${CMAKE_SOURCE_DIR}/terra)
target_compile_options(roverlab_bad_abi_plugin PRIVATE ${ROVERLAB_WARNINGS})

# a plugin of the first ABI version (no per-wheel state), in a folder of its own: still loads
set(ROVERLAB_OLD_PLUGINS ${CMAKE_CURRENT_BINARY_DIR}/old_plugins)
add_library(roverlab_v1_plugin MODULE ${CMAKE_CURRENT_SOURCE_DIR}/terra/v1_plugin.c)
set_target_properties(roverlab_v1_plugin PROPERTIES PREFIX "" OUTPUT_NAME abi_v1
  LIBRARY_OUTPUT_DIRECTORY ${ROVERLAB_OLD_PLUGINS})
target_include_directories(roverlab_v1_plugin PRIVATE ${CMAKE_SOURCE_DIR}/terra)
target_compile_options(roverlab_v1_plugin PRIVATE ${ROVERLAB_WARNINGS})
target_link_libraries(roverlab_v1_plugin PRIVATE ${M_LIB})

# the host: names, flags, parameters, refusals, listing, ROVERLAB_PLUGIN_PATH
roverlab_test(test_plugin_host ${CMAKE_CURRENT_SOURCE_DIR}/terra/test_plugin_host.c)
target_compile_definitions(test_plugin_host PRIVATE ROVERLAB_BAD_PLUGINS="${ROVERLAB_BAD_PLUGINS}"
  ROVERLAB_OLD_PLUGINS="${ROVERLAB_OLD_PLUGINS}")
add_dependencies(test_plugin_host ${ROVERLAB_TEST_PLUGINS} roverlab_bad_abi_plugin roverlab_v1_plugin)
add_test(NAME terra_plugin_host COMMAND test_plugin_host)
set_tests_properties(terra_plugin_host PROPERTIES LABELS terra)

# a plugin built outside the tree against soil_plugin.h alone, loaded through
# ROVERLAB_PLUGIN_PATH (tests/terra/outoftree/build_and_load.sh)
add_test(NAME terra_plugin_out_of_tree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/terra/outoftree/build_and_load.sh
          ${CMAKE_C_COMPILER} ${CMAKE_SOURCE_DIR}/terra $<TARGET_FILE:test_plugin_host>
          ${CMAKE_CURRENT_BINARY_DIR}/plugin_out_of_tree)
set_tests_properties(terra_plugin_out_of_tree PROPERTIES LABELS terra TIMEOUT 120)

# stone fields (terra/stones.c): hull geometry, the power law of the sizes, terra_stones_top;
# placement, burial, determinism, refusals, timing
roverlab_test(test_stones ${CMAKE_CURRENT_SOURCE_DIR}/terra/test_stones.c)
add_test(NAME terra_stones_geometry COMMAND test_stones geometry)
add_test(NAME terra_stones_field COMMAND test_stones field)
set_tests_properties(terra_stones_geometry terra_stones_field PROPERTIES LABELS terra)

# terrain relief (terra/relief.c): the Gaussian random surface's statistics and seed, and
# elevation models from 16-bit PNG and CSV files
roverlab_test(test_relief ${CMAKE_CURRENT_SOURCE_DIR}/terra/test_relief.c)
add_test(NAME terra_gaussian_statistics COMMAND test_relief statistics)
add_test(NAME terra_gaussian_seed COMMAND test_relief seed)
add_test(NAME terra_dem_import COMMAND test_relief dem)
set_tests_properties(terra_gaussian_statistics terra_gaussian_seed terra_dem_import
  PROPERTIES LABELS terra)

# the grid as PNG: a heightmap that the elevation-model importer reads back
roverlab_test(test_terrain_png terra/test_terrain_png.c)
add_test(NAME terra_terrain_png_round_trip COMMAND test_terrain_png)
set_tests_properties(terra_terrain_png_round_trip PROPERTIES LABELS "terra")

# the near-rest shear of a parked wheel takes the moduli of the soil under it: each soil of a
# two-soil grid against a grid of that soil alone
roverlab_test(test_patch_soil ${CMAKE_CURRENT_SOURCE_DIR}/terra/test_patch_soil.c)
add_dependencies(test_patch_soil ${ROVERLAB_TEST_PLUGINS})
add_test(NAME terra_patch_soil_moduli COMMAND test_patch_soil)
set_tests_properties(terra_patch_soil_moduli PROPERTIES LABELS terra)
