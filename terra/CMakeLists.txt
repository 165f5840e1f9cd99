add_library(roverlab_terra OBJECT ground.c plugin_host.c heightfield.c wheel_soil.c stones.c relief.c terrain_png.c)
target_link_libraries(roverlab_terra PUBLIC PkgConfig::PNG)
target_include_directories(roverlab_terra PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(roverlab_terra PRIVATE ${ROVERLAB_WARNINGS} ${ROVERLAB_FAST})
