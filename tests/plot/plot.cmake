# plot.cmake - the plot module: figure sizes and content, data at the pixels the axes say,
# SVG that parses, bad input; and `roverlab plot` end to end and on bad input. Included from
# tests/CMakeLists.txt; the sample files are in tests/plot/data/, broken ones in tests/plot/bad/.
add_executable(test_plot ${CMAKE_CURRENT_SOURCE_DIR}/plot/test_plot.c)
target_link_libraries(test_plot PRIVATE roverlab_plot)
target_include_directories(test_plot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(test_plot PRIVATE ${ROVERLAB_WARNINGS} -Wno-missing-prototypes)
set(ROVERLAB_PLOT_DATA ${CMAKE_CURRENT_SOURCE_DIR}/plot/data)
set(ROVERLAB_PLOT_BAD ${CMAKE_CURRENT_SOURCE_DIR}/plot/bad)
set(ROVERLAB_PLOT_OUT ${CMAKE_BINARY_DIR}/plot_out)
foreach(case kinds front_mapping telemetry_mapping map_mapping other_mappings svg bad_input optim_dir choices)
  add_test(NAME plot_${case} COMMAND test_plot ${case} ${ROVERLAB_PLOT_DATA} ${ROVERLAB_PLOT_OUT}/${case})
endforeach()

find_program(ROVERLAB_XMLLINT xmllint)
if(ROVERLAB_XMLLINT)
  add_test(NAME plot_cli_every_kind COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot/check_plot_cli.sh
    $<TARGET_FILE:roverlab> ${ROVERLAB_PLOT_DATA} ${ROVERLAB_PLOT_OUT}/cli)
else()
  message(STATUS "plot_cli_every_kind disabled: xmllint (libxml2-utils) not found")
endif()

# bad input: exit 2 and one line naming the file, the line or column and what was expected;
# an unwritable figure: exit 1
set(ROVERLAB_PLOT_EXPECT bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh $<TARGET_FILE:roverlab>)
set(ROVERLAB_PLOT_PNG ${ROVERLAB_PLOT_OUT}/bad.png)
add_test(NAME plot_cli_missing_file COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "no_such.csv: cannot open the file" "expected a readable CSV file"
  -- plot telemetry ${ROVERLAB_PLOT_BAD}/no_such.csv --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_empty_csv COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "empty.csv: the file is empty" "expected a header row"
  -- plot wheel ${ROVERLAB_PLOT_BAD}/empty.csv --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_no_rows COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "header_only.csv: a header but no data rows" "expected at least one row"
  -- plot telemetry ${ROVERLAB_PLOT_BAD}/header_only.csv --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_non_numeric_cell COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "text_cell.csv: line 3, column \"w1_slip\": \"abc\"" "expected a finite number"
  -- plot telemetry ${ROVERLAB_PLOT_BAD}/text_cell.csv --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_ragged_row COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "ragged.csv: line 3: 2 fields" "expected 3, as in the header"
  -- plot telemetry ${ROVERLAB_PLOT_BAD}/ragged.csv --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_missing_column COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "wheel_no_dpw.csv: no column \"dp_over_w\"" "expected a roverlab wheel CSV"
  -- plot wheel ${ROVERLAB_PLOT_BAD}/wheel_no_dpw.csv --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_unknown_column COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "telemetry.csv: no column \"slipp\"" "expected a column name"
  -- plot telemetry ${ROVERLAB_PLOT_DATA}/telemetry.csv --columns slip,slipp --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_objectives_needed COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "no_search/evaluations.csv: no search.json beside it" "expected --objectives"
  -- plot front ${ROVERLAB_PLOT_BAD}/no_search --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_malformed_search COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "bad_search/search.json: $: malformed JSON" "expected valid JSON"
  -- plot parallel ${ROVERLAB_PLOT_BAD}/bad_search --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_unknown_kind COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "unknown kind \"scatter\"" "expected telemetry, wheel, front"
  -- plot scatter ${ROVERLAB_PLOT_DATA}/wheel.csv --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_bad_extension COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "wheel.jpg: unknown figure format" "expected a file name ending in .png or .svg"
  -- plot wheel ${ROVERLAB_PLOT_DATA}/wheel.csv --out ${ROVERLAB_PLOT_OUT}/wheel.jpg)
add_test(NAME plot_cli_bad_size COMMAND ${ROVERLAB_PLOT_EXPECT} 2
  "--size \"10x10\"" "expected WxH"
  -- plot wheel ${ROVERLAB_PLOT_DATA}/wheel.csv --size 10x10 --out ${ROVERLAB_PLOT_PNG})
add_test(NAME plot_cli_unwritable_output COMMAND ${ROVERLAB_PLOT_EXPECT} 1
  "no_such_folder/wheel.png: cannot write the figure" "No such file or directory"
  -- plot wheel ${ROVERLAB_PLOT_DATA}/wheel.csv --out ${ROVERLAB_PLOT_OUT}/no_such_folder/wheel.png)

# under the sanitizers: fontconfig keeps the patterns cairo resolves fonts with until the
# process ends, which the leak checker reports; nothing of roverlab's is suppressed
if(ROVERLAB_SANITIZE)
  get_property(ROVERLAB_PLOT_TESTS DIRECTORY PROPERTY TESTS)
  list(FILTER ROVERLAB_PLOT_TESTS INCLUDE REGEX "^plot_")
  set_tests_properties(${ROVERLAB_PLOT_TESTS} PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/plot/lsan.supp:print_suppressions=0")
endif()
