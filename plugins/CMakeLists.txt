# soil-contact models, each a shared library that includes only terra/soil_plugin.h
foreach(model rigid bekker_wong bekker_closed)
  add_library(${model} MODULE ${model}.c)
  set_target_properties(${model} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${ROVERLAB_PLUGINS_BUILD})
  target_include_directories(${model} PRIVATE ${CMAKE_SOURCE_DIR}/terra)
  # errno from libm is never read: let the compiler inline sqrt and fuse sin/cos
  target_compile_options(${model} PRIVATE ${ROVERLAB_WARNINGS} -fno-math-errno)
  target_link_libraries(${model} PRIVATE ${M_LIB})
  install(TARGETS ${model} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/roverlab/plugins)
endforeach()
