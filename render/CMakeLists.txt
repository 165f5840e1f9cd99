# render/: off-screen frames of live runs through sim/include/view.h (OSMesa, fixed-function GL),
# PNG through libpng, the overlay's text through cairo, MP4 through ffmpeg. Never link -lGL:
# the GL entry points must come from OSMesa, or the frames come out blank.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa glu)
pkg_check_modules(RENDER_CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
add_library(roverlab_render STATIC render.c terrain.c bodies.c overlay.c png.c video.c)
target_include_directories(roverlab_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(roverlab_render PUBLIC roverlab_static PRIVATE PkgConfig::OSMESA
  PkgConfig::RENDER_CAIRO PkgConfig::PNG Threads::Threads ${M_LIB})
target_compile_options(roverlab_render PRIVATE ${ROVERLAB_WARNINGS})
