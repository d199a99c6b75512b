add_library(mrknee_controllers STATIC laws.cpp tracking_laws.cpp fsm_law.cpp load_sensor.cpp sensor.cpp sampled_controller.cpp external_law.cpp plugin_law.cpp)
target_include_directories(mrknee_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_controllers PUBLIC mrknee_actuators mrknee_gaits mrknee_simbody PRIVATE mrknee_base mrknee_warnings ${CMAKE_DL_LIBS})
mrknee_use_pch(mrknee_controllers)
