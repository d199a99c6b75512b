find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(_mrknee MODULE module.cpp scenario_binding.cpp tools_binding.cpp)
# Over the library API only (no command-line code, no CLI11); base/ for the errors.
target_link_libraries(_mrknee PRIVATE mrknee_api mrknee_base mrknee_warnings)
mrknee_use_pch(_mrknee)
# The package is build/python/mrknee: the compiled module beside its __init__.py
# and type stubs, importable with PYTHONPATH=build/python.
set(MRKNEE_PY_DIR ${PROJECT_BINARY_DIR}/python/mrknee)
set_target_properties(_mrknee PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MRKNEE_PY_DIR})
foreach(f __init__.py __init__.pyi py.typed)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/mrknee/${f} ${MRKNEE_PY_DIR}/${f} COPYONLY)
endforeach()

if(MRKNEE_TESTS)
  add_test(NAME python.api COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.api PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MRKNEE_BINARY=$<TARGET_FILE:mrknee>;MRKNEE_NO_PLOTS=1"
    TIMEOUT 600)
endif()
