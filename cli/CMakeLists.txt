# The command line: parses, calls the library, prints.
add_library(mrknee_cli_lib STATIC summary.cpp compare.cpp gait_command.cpp commands.cpp sweep_progress.cpp sweep_command.cpp
            geometry_command.cpp damper_command.cpp render_command.cpp bound_command.cpp
            # the library API (api/mrknee.h) the command line and the Python module call
            ${PROJECT_SOURCE_DIR}/api/mrknee.cpp ${PROJECT_SOURCE_DIR}/api/tools.cpp ${PROJECT_SOURCE_DIR}/api/render.cpp)
target_include_directories(mrknee_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(mrknee_cli_lib PUBLIC mrknee_io mrknee_sweeps mrknee_studies mrknee_render mrknee_bound mrknee_biomech mrknee_viz Threads::Threads
                      yaml-cpp CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE mrknee_warnings)
mrknee_use_pch(mrknee_cli_lib)

add_executable(mrknee main.cpp)
target_link_libraries(mrknee PRIVATE mrknee_cli_lib mrknee_warnings)
# The quick start and the tests expect the program at build/mrknee.
set_target_properties(mrknee PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
