# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
add_executable(pinball_bench physics_bench.cpp dqn_bench.cpp)
target_link_libraries(pinball_bench PRIVATE pinball_rl benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(pinball_bench PRIVATE PINBALL_TABLES_DIR="${PROJECT_SOURCE_DIR}/tables")
add_executable(pinball_step_loop step_loop.cpp)
target_link_libraries(pinball_step_loop PRIVATE pinball_physics)
target_compile_definitions(pinball_step_loop PRIVATE PINBALL_TABLES_DIR="${PROJECT_SOURCE_DIR}/tables")
