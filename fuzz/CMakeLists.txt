# libFuzzer targets (MRKNEE_FUZZ=ON, clang++ only). Configure the whole build with
#   CMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer"
# so the project libraries are instrumented; only these targets link -fsanitize=fuzzer (libFuzzer's main).
# .ci/sanitize fuzz does all of that in build-fuzz and runs each target on its seed corpus, fuzz/corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MRKNEE_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

add_executable(mrknee_fuzz_scenario fuzz_scenario_yaml.cpp)
# mrknee_simbody: its headers come in through biomech/scenario.h, so -UNDEBUG (docs/ARCHITECTURE.md, "Platform facts" 1).
target_link_libraries(mrknee_fuzz_scenario PRIVATE mrknee_io mrknee_simbody)

add_executable(mrknee_fuzz_gait_csv fuzz_gait_file.cpp)
target_compile_definitions(mrknee_fuzz_gait_csv PRIVATE MRKNEE_FUZZ_GAIT_EXT=".csv")
target_link_libraries(mrknee_fuzz_gait_csv PRIVATE mrknee_gaits)

add_executable(mrknee_fuzz_gait_mot fuzz_gait_file.cpp)
target_compile_definitions(mrknee_fuzz_gait_mot PRIVATE MRKNEE_FUZZ_GAIT_EXT=".mot")
target_link_libraries(mrknee_fuzz_gait_mot PRIVATE mrknee_gaits)

add_executable(mrknee_fuzz_damper_record fuzz_damper_record.cpp)
target_link_libraries(mrknee_fuzz_damper_record PRIVATE mrknee_io mrknee_simbody)

add_executable(mrknee_fuzz_sweep fuzz_sweep_file.cpp)
target_link_libraries(mrknee_fuzz_sweep PRIVATE mrknee_sweeps mrknee_simbody)

add_executable(mrknee_fuzz_variants fuzz_variants_file.cpp)
target_link_libraries(mrknee_fuzz_variants PRIVATE mrknee_io mrknee_simbody)

foreach(t mrknee_fuzz_scenario mrknee_fuzz_gait_csv mrknee_fuzz_gait_mot mrknee_fuzz_damper_record mrknee_fuzz_sweep
          mrknee_fuzz_variants)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
