find_package(GTest REQUIRED)
# A mrknee built against the other Simbody library (the Release build of Debian's
# source, or Debian's packaged one): tests/test_simbody_libraries.cpp compares
# their metrics, and is skipped without it.
set(MRKNEE_COMPARE_PROGRAM "" CACHE FILEPATH "a mrknee built against the other Simbody library, to compare with")
include(GoogleTest)

# One lean test binary: every tests/test_*.cpp is a suite of it.
file(GLOB MRKNEE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(mrknee_tests ${MRKNEE_TEST_SOURCES})
target_link_libraries(mrknee_tests PRIVATE mrknee_biomech mrknee_cli_lib GTest::gtest_main mrknee_warnings)
mrknee_use_pch(mrknee_tests)
# Tests that compare against measured data read it from the shared folder beside
# the checkout when it exists, and skip otherwise.
target_compile_definitions(mrknee_tests PRIVATE
  MRKNEE_GAIT_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data/gait"
  MRKNEE_BINARY="$<TARGET_FILE:mrknee>"
  MRKNEE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# On that one file, so that changing it recompiles only it.
set_source_files_properties(test_simbody_libraries.cpp PROPERTIES
  COMPILE_DEFINITIONS "MRKNEE_OTHER_PROGRAM=\"${MRKNEE_COMPARE_PROGRAM}\"")
add_dependencies(mrknee_tests mrknee)
# Controller plugins (issue 26): the example SOSMC, and faulty ones built from
# tests/plugins/fault_plugin.c, one per fault; the tests that load them get their paths.
enable_language(C)
set(MRKNEE_FAULT_PLUGINS no_step wrong_version nan_late status_late over_range old_version echo_damper)
set(MRKNEE_PLUGIN_DEFINITIONS "MRKNEE_SOSMC_PLUGIN=\"$<TARGET_FILE:mrknee_sosmc_plugin>\"")
foreach(fault IN LISTS MRKNEE_FAULT_PLUGINS)
  list(FIND MRKNEE_FAULT_PLUGINS ${fault} index)
  math(EXPR number "${index} + 1")
  add_library(mrknee_fault_${fault} MODULE plugins/fault_plugin.c)
  target_include_directories(mrknee_fault_${fault} PRIVATE ${PROJECT_SOURCE_DIR}/controllers/include)
  target_compile_definitions(mrknee_fault_${fault} PRIVATE FAULT=${number})
  add_dependencies(mrknee_tests mrknee_fault_${fault})
  string(TOUPPER ${fault} upper)
  list(APPEND MRKNEE_PLUGIN_DEFINITIONS "MRKNEE_PLUGIN_${upper}=\"$<TARGET_FILE:mrknee_fault_${fault}>\"")
endforeach()
add_dependencies(mrknee_tests mrknee_sosmc_plugin)
set_source_files_properties(test_plugin.cpp test_controller_registry.cpp PROPERTIES
  COMPILE_DEFINITIONS "${MRKNEE_PLUGIN_DEFINITIONS}")
# The run plots (a gnuplot process per simulate or compare) are tested in
# test_run_plots.cpp, which turns them back on; elsewhere they would add about a
# sixth to the suite's time.
gtest_discover_tests(mrknee_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT MRKNEE_NO_PLOTS=1)

# The layering (docs/ARCHITECTURE.md): no include edge between folders that
# tools/include_edges.txt does not list; and the check itself fails on a
# deliberately bad include in a copy of the tree.
add_test(NAME layers.includes COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_includes.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers.include_check_rejects
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/include_check_test.py ${PROJECT_SOURCE_DIR})
# No C++ file over 400 lines unless tools/large_files.txt says why it is one
# concept (issue 24); the check itself fails on a planted 401-line file.
add_test(NAME layers.file_sizes COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_file_sizes.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers.file_size_check_rejects
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/file_size_check_test.py ${PROJECT_SOURCE_DIR})
