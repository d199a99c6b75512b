add_library(mrknee_actuators STATIC sigmoid.cpp damper_element.cpp bpnn.cpp)
target_include_directories(mrknee_actuators PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_actuators PUBLIC mrknee_geometry mrknee_simbody PRIVATE mrknee_warnings)
mrknee_use_pch(mrknee_actuators)
