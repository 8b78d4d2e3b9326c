# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# The Python module `pinball` (docs/python.md): pybind11 bindings over the environment API and
# the agents (pinball_rl) and the cairo renderer (pinball_render, no X11). The package is
# assembled in ${CMAKE_BINARY_DIR}/python/pinball/ (the extension _core*.so next to the
# pure-Python files), so PYTHONPATH=build/default/python finds it. Nothing else depends on it.
if(PINBALL_SANITIZE OR PINBALL_FUZZ)
  # A sanitized extension module does not load into an unsanitized python.
  message(STATUS "Python module: skipped under PINBALL_SANITIZE / PINBALL_FUZZ")
  return()
endif()

# Debian's interpreter (the one python3-numpy and python3-pytest are for), not whatever
# python3 is first on PATH; -DPython3_EXECUTABLE=... chooses another.
if(EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the pinball module")
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_FOUND)
  message(STATUS "Python module: skipped (no Python 3 with its headers: install python3-dev)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module: skipped (pybind11 not found: install pybind11-dev)")
  return()
endif()
message(STATUS "Python module: building for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

# The libraries the module links are static: compile them position-independent so they can go
# into a shared object, with hidden symbols (the module exports only its init function, and
# calls inside them stay direct, as in the executable).
set_target_properties(pinball_core pinball_physics pinball_game pinball_scores pinball_rl
                      pinball_chart pinball_render
                      PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                 VISIBILITY_INLINES_HIDDEN ON)

set(PINBALL_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/pinball)
pybind11_add_module(pinball_python MODULE NO_EXTRAS
  src/module.cpp
  src/py_env.cpp
  src/thread_pool.cpp
  src/frame.cpp
  src/snapshot.cpp)
target_link_libraries(pinball_python PRIVATE pinball_rl pinball_render)
# pinball.__version__ and `pinball --version` (test_packaging.py checks the Python side's literal
# against it, which pyproject.toml reads).
target_compile_definitions(pinball_python PRIVATE PINBALL_VERSION="${PROJECT_VERSION}")
set_target_properties(pinball_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${PINBALL_PYTHON_DIR})

# The pure-Python half, copied next to the extension at build time.
set(pinball_py_files __init__.py _spaces.py torch_export.py _core.pyi py.typed)
set(pinball_py_outputs)
foreach(f ${pinball_py_files})
  add_custom_command(OUTPUT ${PINBALL_PYTHON_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/pinball/${f}
            ${PINBALL_PYTHON_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pinball/${f})
  list(APPEND pinball_py_outputs ${PINBALL_PYTHON_DIR}/${f})
endforeach()
add_custom_target(pinball_python_files ALL DEPENDS ${pinball_py_outputs})
# The module finds the shipped tables at run time (tables_dir(), src/physics/table_paths.cpp):
# in the build tree through this link beside it.
file(MAKE_DIRECTORY ${PINBALL_PYTHON_DIR})
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/tables" "${PINBALL_PYTHON_DIR}/tables" SYMBOLIC)
add_dependencies(pinball_python pinball_python_files)

# The pytest suite (python/tests), against the real `pinball` binary for the CLI comparisons.
# numpy and pytest are Debian's python3-numpy and python3-pytest (build.sh installs them).
# Gymnasium is not a Debian package: its released source (1.3.0, unmodified) is provided beside
# the repository, in ../shared/third_party/gymnasium-1.3.0 (CI has it there too), or
# wherever PINBALL_GYMNASIUM_SRC says. When it is there, it goes on the suite's PYTHONPATH, so
# that test_gymnasium.py runs Gymnasium's own check_env and make_vec (skipped, with the reason,
# without it).
if(PINBALL_BUILD_TESTS)
  set(PINBALL_GYMNASIUM_SRC "$ENV{PINBALL_GYMNASIUM_SRC}" CACHE PATH
      "Gymnasium's source for the Python tests (a folder holding gymnasium/)")
  if(NOT PINBALL_GYMNASIUM_SRC)
    get_filename_component(_gym_src "${PROJECT_SOURCE_DIR}/../shared/third_party/gymnasium-1.3.0"
                           ABSOLUTE)
    if(EXISTS "${_gym_src}/gymnasium/__init__.py")
      set(PINBALL_GYMNASIUM_SRC "${_gym_src}" CACHE PATH
          "Gymnasium's source for the Python tests (a folder holding gymnasium/)" FORCE)
    endif()
  endif()
  set(_pytest_path "${CMAKE_BINARY_DIR}/python")
  if(PINBALL_GYMNASIUM_SRC AND EXISTS "${PINBALL_GYMNASIUM_SRC}/gymnasium/__init__.py")
    message(STATUS "Python tests: with Gymnasium from ${PINBALL_GYMNASIUM_SRC}")
    string(APPEND _pytest_path ":${PINBALL_GYMNASIUM_SRC}")
  else()
    message(STATUS "Python tests: without Gymnasium (not found beside the repository; "
                   "set PINBALL_GYMNASIUM_SRC): its conformance tests are skipped")
  endif()
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    TIMEOUT 300
    COST 100
    ENVIRONMENT "PYTHONPATH=${_pytest_path};PINBALL_BINARY=$<TARGET_FILE:pinball>;PINBALL_CMAKE_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
endif()
