# The example controller plugin (examples/plugin/sosmc.c): a MODULE library that
# `controller.plugin.path` names, built from plain C99 against the installed
# header alone. It sits beside the build's program as
# build/examples/plugin/libmrknee_sosmc_plugin.so.
enable_language(C)
add_library(mrknee_sosmc_plugin MODULE sosmc.c)
set_target_properties(mrknee_sosmc_plugin PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF PREFIX "lib")
target_include_directories(mrknee_sosmc_plugin PRIVATE ${PROJECT_SOURCE_DIR}/controllers/include)
target_compile_options(mrknee_sosmc_plugin PRIVATE -Wall -Wextra -pedantic)
target_link_libraries(mrknee_sosmc_plugin PRIVATE m)
