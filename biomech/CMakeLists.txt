add_library(mrknee_biomech STATIC scenario.cpp scenario_keys.cpp controller_registry.cpp knee_model.cpp gait_rig.cpp grf_data.cpp walk_metrics.cpp knee_torque.cpp terrain.cpp hip_path.cpp prosthetic_thigh.cpp hip_drive.cpp person.cpp run.cpp fixed_step.cpp metrics.cpp noise_floor.cpp simbody_build.cpp)
target_include_directories(mrknee_biomech PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrknee_biomech PUBLIC mrknee_base mrknee_controllers mrknee_actuators mrknee_gaits mrknee_geometry mrknee_simbody
                      PRIVATE mrknee_warnings)
mrknee_use_pch(mrknee_biomech)
# Walking: the contacts, failures and ground-reaction comparison of the stride metrics.
target_sources(mrknee_biomech PRIVATE walk_contacts.cpp walk_failures.cpp stance_grf.cpp)
target_link_libraries(mrknee_biomech PRIVATE fmt::fmt)
# The Simbody the program was built against, for run.json and --version.
set_source_files_properties(simbody_build.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                            COMPILE_DEFINITIONS MRKNEE_SIMBODY_VERSION="${Simbody_VERSION}")
