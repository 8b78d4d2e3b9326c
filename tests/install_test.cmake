# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# The install test (ctest: install_test): `cmake --install` into a temporary prefix, then the
# installed binary plays and checks tables found beside it, and, copied elsewhere, through
# XDG_DATA_DIRS; the desktop entry, its icon and metainfo are where a desktop looks for them,
# and the copyright file, man page and completions are installed. The build's layout (the
# command's name, the folders: CMakeLists.txt, docs/install.md) is read from
# BUILD/packaging/layout.cmake, so the test holds for any CMAKE_INSTALL_BINDIR / DATADIR.
# Run with -DBUILD=<build dir> -DPREFIX=<empty temporary prefix>.
include("${BUILD}/packaging/layout.cmake")
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
set(tables "${PINBALL_INSTALL_TABLES_DIR}")
set(share "${CMAKE_INSTALL_DATAROOTDIR}")
set(wanted ${CMAKE_INSTALL_BINDIR}/${PINBALL_EXE_NAME} ${tables}/arcade.toml ${tables}/comet.toml
           ${tables}/single.toml ${tables}/composite.toml ${tables}/agents/arcade-dqn.agent
           ${share}/applications/${PINBALL_APP_ID}.desktop
           ${share}/icons/hicolor/scalable/apps/${PINBALL_APP_ID}.svg
           ${share}/metainfo/${PINBALL_APP_ID}.metainfo.xml ${CMAKE_INSTALL_DOCDIR}/copyright)
if(PINBALL_MANPAGE)
  list(APPEND wanted ${CMAKE_INSTALL_MANDIR}/man6/${PINBALL_EXE_NAME}.6.gz
                     ${share}/bash-completion/completions/${PINBALL_EXE_NAME}
                     ${PINBALL_ZSH_DIR}/_${PINBALL_EXE_NAME})
endif()
foreach(f ${wanted})
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
# The composite claim's research tables (tables/composite-test/) are not shipped.
if(EXISTS "${PREFIX}/${tables}/composite-test")
  message(FATAL_ERROR "installed, but not a shipped table: ${PREFIX}/${tables}/composite-test")
endif()
file(READ "${PREFIX}/${share}/applications/${PINBALL_APP_ID}.desktop" desktop)
foreach(key "Exec=${PINBALL_EXE_NAME} play" "Icon=${PINBALL_APP_ID}" "Type=Application")
  string(FIND "${desktop}" "${key}" at)
  if(at LESS 0)
    message(FATAL_ERROR "${PINBALL_APP_ID}.desktop lacks '${key}'")
  endif()
endforeach()

# Runs the installed binary with a clean environment (no PINBALL_TABLES_DIR, no XDG dirs of
# the caller's), expects exit 0 and `want` in its output (stdout or stderr).
function(expect_run want)
  execute_process(COMMAND env -u PINBALL_TABLES_DIR -u XDG_DATA_HOME -u XDG_DATA_DIRS
                          HOME=${PREFIX}/home ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}${err}")
  endif()
  string(FIND "${out}${err}" "${want}" at)
  if(at LESS 0)
    message(FATAL_ERROR "${ARGN}: no '${want}' in\n${out}${err}")
  endif()
endfunction()

set(bin "${PREFIX}/${CMAKE_INSTALL_BINDIR}/${PINBALL_EXE_NAME}")
expect_run("(${PREFIX}/${tables}/arcade.toml)" "${bin}" eval --agent flail
           --table arcade --balls 20 --seed 1)
expect_run("mean score per ball" "${bin}" eval --agent cheat --table single --balls 20 --seed 1)
expect_run("arcade" "${bin}" check-table arcade)
expect_run("table 'comet'" "${bin}" check-table --strict comet)
expect_run("composite" "${bin}" check-table "${PREFIX}/${tables}/composite.toml")
# The shipped agent files are found beside the tables.
expect_run("agents/arcade-dqn.agent" "${bin}" eval --agent dqn --table arcade --balls 2 --seed 1)
expect_run("${PINBALL_EXE_NAME} ${PROJECT_VERSION}" "${bin}" --version)

# Elsewhere, with no tables beside it: found through XDG_DATA_DIRS (DIR/<data name>/tables).
file(MAKE_DIRECTORY "${PREFIX}/elsewhere/bin" "${PREFIX}/xdg")
file(COPY "${bin}" DESTINATION "${PREFIX}/elsewhere/bin")
file(CREATE_LINK "${PREFIX}/${tables}/.." "${PREFIX}/xdg/${PINBALL_DATA_NAME}" SYMBOLIC)
execute_process(COMMAND env -u PINBALL_TABLES_DIR -u XDG_DATA_HOME HOME=${PREFIX}/home
                        XDG_DATA_DIRS=${PREFIX}/xdg "${PREFIX}/elsewhere/bin/${PINBALL_EXE_NAME}"
                        eval --agent flail --table single --balls 5 --seed 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${out}" "(${PREFIX}/xdg/${PINBALL_DATA_NAME}/tables/single.toml)" at)
if(NOT rc EQUAL 0 OR at LESS 0)
  message(FATAL_ERROR "through XDG_DATA_DIRS: exit ${rc}\n${out}${err}")
endif()
# And with none anywhere: a clear error naming where it looked, exit 2.
execute_process(COMMAND env -u PINBALL_TABLES_DIR -u XDG_DATA_HOME HOME=${PREFIX}/home
                        XDG_DATA_DIRS=${PREFIX}/nowhere
                        "${PREFIX}/elsewhere/bin/${PINBALL_EXE_NAME}" eval
                        --agent flail --table single --balls 5 --seed 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "no shipped tables found (looked in" at)
if(NOT rc EQUAL 2 OR at LESS 0)
  message(FATAL_ERROR "with no tables: exit ${rc}, wanted 2 and a message\n${out}${err}")
endif()
file(REMOVE_RECURSE "${PREFIX}")
message(STATUS "install test: ok")
