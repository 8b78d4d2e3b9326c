# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# The composite-test tables (ctest: composite_test_tables), through the path a user takes:
# each tables/composite-test/gen-N.toml is what `/usr/bin/python3 tools/gen_composite_tables.py
# --seed N` writes, byte for byte, and every table in tables/composite-test/ passes
# `pinball check-table --strict` (loads, no warning). docs/results.md, "A fair test of the
# composite claim", says what the tables are for.
# Run with -DSRC=<source dir> -DPINBALL=<the pinball binary> -DPYTHON=/usr/bin/python3
# -DWORK=<an empty temporary folder>.
set(dir "${SRC}/tables/composite-test")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(GLOB gen_tables RELATIVE "${dir}" "${dir}/gen-*.toml")
list(LENGTH gen_tables n)
if(n LESS 4)
  message(FATAL_ERROR "expected gen-1.toml .. gen-4.toml in ${dir}, found ${n}: ${gen_tables}")
endif()
foreach(name ${gen_tables})
  string(REGEX REPLACE "^gen-([0-9]+)\\.toml$" "\\1" seed "${name}")
  if(seed STREQUAL name)
    message(FATAL_ERROR "${dir}/${name}: not named gen-SEED.toml")
  endif()
  execute_process(COMMAND "${PYTHON}" "${SRC}/tools/gen_composite_tables.py" --seed ${seed}
                          --out "${WORK}/${name}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gen_composite_tables.py --seed ${seed}: exit ${rc}\n${err}")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK}/${name}" "${dir}/${name}"
                  RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${dir}/${name} is not what gen_composite_tables.py --seed ${seed} "
                        "writes (${WORK}/${name}); regenerate it or find what changed")
  endif()
  # Deterministic: stdout gives the same bytes as --out.
  execute_process(COMMAND "${PYTHON}" "${SRC}/tools/gen_composite_tables.py" --seed ${seed}
                  OUTPUT_FILE "${WORK}/stdout-${name}" RESULT_VARIABLE rc)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK}/stdout-${name}"
                          "${dir}/${name}" RESULT_VARIABLE same)
  if(NOT rc EQUAL 0 OR NOT same EQUAL 0)
    message(FATAL_ERROR "gen_composite_tables.py --seed ${seed} on stdout differs from --out")
  endif()
endforeach()
file(GLOB all_tables "${dir}/*.toml")
list(LENGTH all_tables n)
if(n LESS 6)
  message(FATAL_ERROR "expected at least 6 tables in ${dir}, found ${n}")
endif()
foreach(t ${all_tables})
  execute_process(COMMAND "${PINBALL}" check-table --strict "${t}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES ": ok: ")
    message(FATAL_ERROR "pinball check-table --strict ${t}: exit ${rc}\n${out}${err}")
  endif()
endforeach()
message(STATUS "composite-test tables: ${n} pass check-table --strict; the gen tables are the generator's")
