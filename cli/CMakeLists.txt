# The command line: parses, calls the library, prints.
add_library(mrknee_cli_lib STATIC summary.cpp compare.cpp gait_command.cpp commands.cpp sweep_progress.cpp sweep_command.cpp
            geometry_command.cpp damper_command.cpp render_command.cpp bound_command.cpp)
target_include_directories(mrknee_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
# Over the library API alone (docs/ARCHITECTURE.md, "Layers"): every file,
# figure and picture of the commands goes through api/; base/ for the errors.
target_link_libraries(mrknee_cli_lib PUBLIC mrknee_api
                      PRIVATE mrknee_base Threads::Threads CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json mrknee_warnings)
mrknee_use_pch(mrknee_cli_lib)

add_executable(mrknee main.cpp)
target_link_libraries(mrknee PRIVATE mrknee_cli_lib mrknee_warnings)
# The quick start and the tests expect the program at build/mrknee.
set_target_properties(mrknee PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
