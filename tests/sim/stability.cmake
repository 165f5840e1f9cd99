# stability metrics test (sim/stability.c), included from tests/CMakeLists.txt
add_executable(test_stability ${CMAKE_CURRENT_SOURCE_DIR}/sim/test_stability.c ${CMAKE_SOURCE_DIR}/sim/stability.c)
target_include_directories(test_stability PRIVATE ${CMAKE_SOURCE_DIR}/sim ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(test_stability PRIVATE m)
add_test(NAME sim_stability COMMAND test_stability)
