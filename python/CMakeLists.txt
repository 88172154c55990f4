# The Python module: `import eom` (pybind11), built for Debian's python3.
# build/python is a ready package directory: PYTHONPATH=build/python.
set(PYBIND11_FINDPYTHON ON)
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)  # Debian's, which has NumPy; not a python3 earlier on PATH
endif()
find_package(pybind11 2.6 CONFIG REQUIRED)

set(EOM_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/eom)

# one translation unit per part of the API: the two cores compile them side by side
pybind11_add_module(eom_python MODULE NO_EXTRAS  # no LTO: its serial link cost CI a minute, for calls into a non-LTO library
  src/module.cpp
  src/model_bindings.cpp
  src/data_bindings.cpp
  src/algorithm_bindings.cpp
  src/symbolic_bindings.cpp
  src/simulation_bindings.cpp
  src/pickle.cpp
)
set_target_properties(eom_python PROPERTIES OUTPUT_NAME _eom LIBRARY_OUTPUT_DIRECTORY ${EOM_PYTHON_PACKAGE_DIR})
target_link_libraries(eom_python PRIVATE eom::eom fmt::fmt nlohmann_json::nlohmann_json)
eom_set_warnings(eom_python)
# -O1: pybind11's dispatch, not the dynamics (the library is -O3); a call
# (mass_matrix of the three-link biped, 1.0 us) costs the same as at -O2, and
# the module compiles 17% faster (docs/development.md)
target_compile_options(eom_python PRIVATE $<$<CONFIG:Release>:-O1>)

# the pure-Python part of the package, copied next to the extension
set(EOM_PYTHON_SOURCES __init__.py _sympy.py _hybrid.py)
set(copied)
foreach(f ${EOM_PYTHON_SOURCES})
  add_custom_command(OUTPUT ${EOM_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/eom/${f} ${EOM_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eom/${f})
  list(APPEND copied ${EOM_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(eom_python_sources ALL DEPENDS ${copied})
add_dependencies(eom_python eom_python_sources)

# cmake --install: where Debian's python3 looks (prefix /usr: lib/python3/dist-packages;
# /usr/local and others: lib/python3.X/dist-packages)
if(NOT EOM_PYTHON_INSTALL_DIR)
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(EOM_PYTHON_INSTALL_DIR lib/python3/dist-packages)
  else()
    set(EOM_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
  endif()
endif()
install(TARGETS eom_python LIBRARY DESTINATION ${EOM_PYTHON_INSTALL_DIR}/eom)
foreach(f ${EOM_PYTHON_SOURCES})
  install(FILES eom/${f} DESTINATION ${EOM_PYTHON_INSTALL_DIR}/eom)
endforeach()

if(EOM_BUILD_TESTS)
  # each test file is its own ctest test, so ctest -j runs them side by side
  file(GLOB EOM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${EOM_PYTHON_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python.${name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${t}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;EOM_BINARY=$<TARGET_FILE:eom_cli>;EOM_ROBOTS_DIR=${EOM_ROBOTS_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
      SKIP_RETURN_CODE 5)
  endforeach()
endif()
