# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# libFuzzer harnesses (clang only): configured from the top level with -DPINBALL_FUZZ=ON, which
# also instruments every library (-fsanitize=fuzzer-no-link,address,undefined). tools/fuzz.sh
# builds and runs them; tests/fuzz/regress_test.cpp replays their inputs in the normal suite.
set(PINBALL_FUZZ_TARGETS table agent scores)
foreach(t IN LISTS PINBALL_FUZZ_TARGETS)
  add_executable(fuzz_${t} fuzz_${t}.cpp ${t}_harness.cpp)
  target_link_libraries(fuzz_${t} PRIVATE pinball_rl pinball_scores)
  target_compile_definitions(fuzz_${t} PRIVATE PINBALL_TABLES_DIR="${PROJECT_SOURCE_DIR}/tables")
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz DEPENDS fuzz_table fuzz_agent fuzz_scores)
