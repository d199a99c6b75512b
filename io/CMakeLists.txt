# io/ (docs/ARCHITECTURE.md): every file format the program reads and writes:
# scenario YAML (the one YAML-to-key conversion), input files, run directories,
# gnuplot figures and the run plots, damper records, variants files. Used by
# the studies, the API and the program; it calls none of them.
add_library(mrknee_io STATIC scenario_yaml.cpp yaml_keys.cpp outputs.cpp input_file.cpp plot.cpp run_plots.cpp compare_plots.cpp run_plot_parts.cpp
            damper_data.cpp variants_file.cpp metric_fields.cpp
            timeseries_columns.cpp)
target_include_directories(mrknee_io PUBLIC ${PROJECT_SOURCE_DIR})
# yaml-cpp is PUBLIC: io/yaml_keys.h takes a YAML::Node (the sweep file's parser converts through it).
target_link_libraries(mrknee_io PUBLIC mrknee_base mrknee_biomech yaml-cpp
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json mrknee_warnings)
mrknee_use_pch(mrknee_io)
