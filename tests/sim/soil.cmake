# soil files (sim/soil_load.c, assets/soils), included from tests/CMakeLists.txt;
# paths are relative to tests/ (CMAKE_CURRENT_SOURCE_DIR there)
roverlab_test(test_soil_load sim/test_soil_load.c)
add_test(NAME sim_soil_files COMMAND test_soil_load)
