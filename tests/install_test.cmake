# The install test (ctest: install_test): `cmake --install` into a temporary prefix, then the
# installed binary plays and checks tables found beside it, and, copied elsewhere, through
# XDG_DATA_DIRS; the desktop entry and the icon are where a desktop looks for them.
# Run with -DBUILD=<build dir> -DPREFIX=<empty temporary prefix>.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(f bin/pinball share/pinball/tables/arcade.toml share/pinball/tables/single.toml
          share/pinball/tables/composite.toml share/applications/pinball.desktop
          share/icons/hicolor/scalable/apps/pinball.svg)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
# The composite claim's research tables (tables/composite-test/) are not shipped.
if(EXISTS "${PREFIX}/share/pinball/tables/composite-test")
  message(FATAL_ERROR "installed, but not a shipped table: ${PREFIX}/share/pinball/tables/composite-test")
endif()
file(READ "${PREFIX}/share/applications/pinball.desktop" desktop)
foreach(key "Exec=pinball play" "Icon=pinball" "Type=Application")
  string(FIND "${desktop}" "${key}" at)
  if(at LESS 0)
    message(FATAL_ERROR "pinball.desktop lacks '${key}'")
  endif()
endforeach()

# Runs the installed binary with a clean environment (no PINBALL_TABLES_DIR, no XDG dirs of
# the caller's), expects exit 0 and `want` in its output.
function(expect_run want)
  execute_process(COMMAND env -u PINBALL_TABLES_DIR -u XDG_DATA_HOME -u XDG_DATA_DIRS
                          HOME=${PREFIX}/home ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}${err}")
  endif()
  string(FIND "${out}" "${want}" at)
  if(at LESS 0)
    message(FATAL_ERROR "${ARGN}: no '${want}' in\n${out}")
  endif()
endfunction()

set(bin "${PREFIX}/bin/pinball")
expect_run("(${PREFIX}/share/pinball/tables/arcade.toml)" "${bin}" eval --agent flail
           --table arcade --balls 20 --seed 1)
expect_run("mean score per ball" "${bin}" eval --agent cheat --table single --balls 20 --seed 1)
expect_run("arcade" "${bin}" check-table arcade)
expect_run("composite" "${bin}" check-table "${PREFIX}/share/pinball/tables/composite.toml")

# Elsewhere, with no tables beside it: found through XDG_DATA_DIRS.
file(MAKE_DIRECTORY "${PREFIX}/elsewhere/bin")
file(COPY "${bin}" DESTINATION "${PREFIX}/elsewhere/bin")
execute_process(COMMAND env -u PINBALL_TABLES_DIR -u XDG_DATA_HOME HOME=${PREFIX}/home
                        XDG_DATA_DIRS=${PREFIX}/share "${PREFIX}/elsewhere/bin/pinball" eval
                        --agent flail --table single --balls 5 --seed 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}" "(${PREFIX}/share/pinball/tables/single.toml)" at)
if(NOT rc EQUAL 0 OR at LESS 0)
  message(FATAL_ERROR "through XDG_DATA_DIRS: exit ${rc}\n${out}${err}")
endif()
# And with none anywhere: a clear error naming where it looked, exit 2.
execute_process(COMMAND env -u PINBALL_TABLES_DIR -u XDG_DATA_HOME HOME=${PREFIX}/home
                        XDG_DATA_DIRS=${PREFIX}/nowhere "${PREFIX}/elsewhere/bin/pinball" eval
                        --agent flail --table single --balls 5 --seed 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "no shipped tables found (looked in" at)
if(NOT rc EQUAL 2 OR at LESS 0)
  message(FATAL_ERROR "with no tables: exit ${rc}, wanted 2 and a message\n${out}${err}")
endif()
file(REMOVE_RECURSE "${PREFIX}")
message(STATUS "install test: ok")
