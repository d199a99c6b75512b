add_library(mrknee_cli_lib STATIC scenario_yaml.cpp outputs.cpp summary.cpp compare.cpp gait_command.cpp plot.cpp run_plots.cpp commands.cpp
            sweep_spec.cpp sweep_random.cpp sweep_results.cpp sweep_progress.cpp sweep_engine.cpp sweep_merge.cpp sweep_plots.cpp
            geometry_command.cpp geometry_variants.cpp input_file.cpp damper_data.cpp damper_command.cpp render_command.cpp render_scene.cpp bound_command.cpp
            # the library API (api/mrknee.h) the command line and the Python module call
            ${PROJECT_SOURCE_DIR}/api/mrknee.cpp)
target_include_directories(mrknee_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(mrknee_cli_lib PUBLIC MRKNEE_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(mrknee_cli_lib PUBLIC mrknee_biomech mrknee_bound mrknee_viz Threads::Threads yaml-cpp CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE mrknee_warnings)
mrknee_use_pch(mrknee_cli_lib)

add_executable(mrknee main.cpp)
target_link_libraries(mrknee PRIVATE mrknee_cli_lib mrknee_warnings)
# The quick start and the tests expect the program at build/mrknee.
set_target_properties(mrknee PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
