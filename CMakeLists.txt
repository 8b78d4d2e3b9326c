cmake_minimum_required(VERSION 3.25)
project(pinball VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries compile side by side instead of layer after layer (a static library
# links nothing, so it need not wait for the ones below it); only the executables wait.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PINBALL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PINBALL_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PINBALL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(PINBALL_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang only; see tools/fuzz.sh)" OFF)
option(PINBALL_PCH "With clang++: precompile the Eigen, GoogleTest and CLI11 headers (shorter builds)" ON)
option(PINBALL_PYTHON "Build the Python module in python/ (skipped if pybind11 or Python's headers are missing)" ON)
option(PINBALL_UNITY "Compile the command-line front end and the test binaries as unity builds (shorter full builds; OFF: one file at a time, quicker rebuilds of one file)" ON)

# Determinism: no fused multiply-add contraction, never fast-math (DESIGN.md).
add_compile_options(-Wall -Wextra -pedantic -ffp-contract=off)
if(PINBALL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PINBALL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PINBALL_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++): libFuzzer is "
                        "part of clang")
  endif()
  # Coverage instrumentation and sanitizers in every library; the harnesses add the fuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

# --- libraries, one per layer; dependencies point down only -------------------
add_library(pinball_core
  src/core/check.cpp
  src/core/rng.cpp
  src/core/stats.cpp
  src/core/hash.cpp
  src/core/file.cpp
  src/core/stop_signals.cpp
  src/core/text.cpp)
target_include_directories(pinball_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(pinball_core PUBLIC Eigen3::Eigen)

add_library(pinball_physics
  src/physics/geometry.cpp
  src/physics/invariants.cpp
  src/physics/table.cpp
  src/physics/table_check.cpp
  src/physics/table_loader.cpp
  src/physics/table_paths.cpp
  src/physics/world.cpp)
if(PINBALL_FUZZ)
  # The parser compiled in (toml++ is header-only capable), so the fuzzer sees and explores it;
  # Debian's libtomlplusplus.so is not instrumented.
  target_compile_definitions(pinball_physics PRIVATE TOML_HEADER_ONLY=1)
else()
  target_link_libraries(pinball_physics PUBLIC pinball_core PRIVATE tomlplusplus::tomlplusplus)
endif()
target_link_libraries(pinball_physics PUBLIC pinball_core)

add_library(pinball_game
  src/game/game.cpp
  src/game/replay.cpp)
target_link_libraries(pinball_game PUBLIC pinball_physics)

# The human scores file (no X11), shared by the front end and `compare`.
add_library(pinball_scores
  src/game/scores.cpp)
target_include_directories(pinball_scores PUBLIC ${PROJECT_SOURCE_DIR}/include)

add_library(pinball_rl
  src/rl/environment.cpp
  src/rl/agents.cpp
  src/rl/evaluate.cpp
  src/rl/agent_controller.cpp
  src/rl/params.cpp
  src/rl/discretiser.cpp
  src/rl/cheat.cpp
  src/rl/q_learning.cpp
  src/rl/switched_q.cpp
  src/rl/agent_file.cpp
  src/rl/train.cpp
  src/rl/tile_q.cpp
  src/rl/mlp.cpp
  src/rl/dqn.cpp
  src/rl/planner.cpp)
target_link_libraries(pinball_rl PUBLIC pinball_game)

# The X11 front end: the only code that includes Xlib or cairo. It drives the game and a
# Controller it is handed; it does not depend on the agents (pinball_rl).
find_package(X11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
if(NOT TARGET X11::Xext)
  message(FATAL_ERROR "libXext (MIT-SHM) not found: install libxext-dev")
endif()
# The cairo half (no X11): session, layout, renderer, offscreen screenshots; the Python
# module's render() uses it without Xlib.
add_library(pinball_render
  src/view/layout.cpp
  src/view/session.cpp
  src/view/session_match.cpp
  src/view/renderer.cpp
  src/view/table_art.cpp
  src/view/hud.cpp
  src/view/screenshot.cpp
  src/view/sound_cues.cpp
  src/view/sound_synth.cpp
  src/view/sound_mixer.cpp)
target_link_libraries(pinball_render PUBLIC pinball_game pinball_scores pinball_chart
                      PkgConfig::CAIRO)
# The window and the sound device: X11 in x11_window.cpp only; ALSA (libasound2-dev) in
# audio_alsa.cpp only, driven by a mixer thread (sound_output.cpp) and the WAV renderer.
add_library(pinball_view
  src/view/x11_window.cpp
  src/view/sound_output.cpp
  src/view/sound_wav.cpp
  src/view/audio_alsa.cpp)
find_package(ALSA REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(pinball_view PUBLIC pinball_render PRIVATE X11::X11 X11::Xext ALSA::ALSA
                      Threads::Threads)

# Charts (cairo, no X11): learning curves and bar charts, shared by the CLI and the window.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PB_CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(pinball_chart src/view/chart.cpp)
target_link_libraries(pinball_chart PUBLIC pinball_core PRIVATE PkgConfig::PB_CAIRO)

add_executable(pinball
  src/app/main.cpp
  src/app/cmd_eval.cpp
  src/app/cmd_check_table.cpp
  src/app/cmd_train.cpp
  src/app/cmd_agents.cpp
  src/app/cmd_plot.cpp
  src/app/cmd_compare.cpp
  src/app/cmd_experiment.cpp
  src/app/cmd_play.cpp
  src/app/cmd_replay.cpp
  src/app/cmd_soak.cpp
  src/app/common.cpp
  src/app/json.cpp)
target_link_libraries(pinball PRIVATE pinball_rl pinball_view pinball_chart pinball_scores CLI11::CLI11)
# Every command's file includes CLI11 (header-only): compiled one by one, g++ 12 spends most
# of each file's time on it again (a file with only an option and CLI11_PARSE takes 7 to 11 s
# at -O3). As a unity build (batches of 8 files) it is compiled twice, not 13 times.
if(PINBALL_UNITY)
  set_target_properties(pinball PROPERTIES UNITY_BUILD ON)
endif()
target_include_directories(pinball PRIVATE ${PROJECT_SOURCE_DIR}/src/app)
target_compile_definitions(pinball PRIVATE PINBALL_VERSION="${PROJECT_VERSION}")
# The binary finds its tables at run time (tables_dir() in src/physics/table_paths.cpp): in a build
# tree through this link beside it, once installed in ../share/pinball/tables.
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/tables" "${CMAKE_BINARY_DIR}/tables" SYMBOLIC)

# `cmake --install build/default --prefix P`: P/bin/pinball, P/share/pinball/tables/*.toml,
# a desktop entry and an icon where a Linux desktop looks for them.
include(GNUInstallDirs)
install(TARGETS pinball RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# tables/composite-test/ holds research tables (docs/results.md), not shipped ones: not installed.
install(DIRECTORY tables/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pinball/tables
        FILES_MATCHING PATTERN "*.toml" PATTERN "*.agent" PATTERN "composite-test" EXCLUDE)
install(FILES data/pinball.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES data/pinball.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)

if(PINBALL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PINBALL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(PINBALL_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ is skipped")
  endif()
endif()

# The Python module (python/CMakeLists.txt: skipped with a message when it cannot be built).
if(PINBALL_PYTHON)
  add_subdirectory(python)
else()
  message(STATUS "Python module: off (PINBALL_PYTHON=OFF)")
endif()

# Developer tool (not installed): trajectory dumps for tools/render_table.py.
add_executable(pinball_trace tools/trace.cpp)
target_link_libraries(pinball_trace PRIVATE pinball_rl)
# Developer tool (not installed): a person stand-in with a reaction time (tools/reaction_bot.cpp).
add_executable(pinball_reaction tools/reaction_bot.cpp)
target_link_libraries(pinball_reaction PRIVATE pinball_game)

# Precompiled headers for clang++ builds (the asan preset, the fuzzers): Eigen (in every file,
# through core/types.hpp), GoogleTest (every test) and CLI11 (every command). Measured in CI on
# a fresh clone: the clang++ sanitized build with the soak beside it took 262 s with them and
# 315 s without; g++ 12's optimised build took about 335 s with them and 290 s without, so g++
# builds go without. Only third-party headers, so a missing #include of ours still fails.
if(PINBALL_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  foreach(t pinball_core pinball_physics pinball_game pinball_rl pinball_render pinball_view
            pinball_chart pinball_trace pinball_reaction)
    if(TARGET ${t})
      target_precompile_headers(${t} PRIVATE <Eigen/Core> <vector> <string>)
    endif()
  endforeach()
  target_precompile_headers(pinball PRIVATE <Eigen/Core> <CLI/CLI.hpp> <vector> <string>)
endif()
