# install.cmake - installs the build into a temporary prefix and builds a user's program
# against it through pkg-config (tests/install/run_install_test.sh). Included from
# tests/CMakeLists.txt. Needs the library, the executable and pkg-config; the test runs
# `cmake --install` on this build tree, so build everything first (`ninja` / `cmake --build`).
find_program(ROVERLAB_PKG_CONFIG_EXE pkg-config)
find_program(ROVERLAB_BASH_EXE bash)
if(ROVERLAB_PKG_CONFIG_EXE AND ROVERLAB_BASH_EXE)
  add_test(NAME install_consumer
    COMMAND ${ROVERLAB_BASH_EXE} ${CMAKE_SOURCE_DIR}/tests/install/run_install_test.sh
            ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(install_consumer PROPERTIES LABELS install TIMEOUT 300
    ENVIRONMENT "CC=${CMAKE_C_COMPILER}")
else()
  message(STATUS "install_consumer test disabled: pkg-config or bash not found")
endif()
