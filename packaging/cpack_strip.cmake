# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# CPACK_PRE_BUILD_SCRIPTS (CMakeLists.txt): run by cpack after it has installed the package's
# files into its staging folder. Strips the executable as Debian's dh_strip does, without the
# .comment and .note sections that CPACK_STRIP_FILES' plain strip leaves (lintian:
# binary-has-unneeded-section).
if(NOT CPACK_PINBALL_STRIP)
  return()
endif()
file(GLOB_RECURSE _exes "${CPACK_TEMPORARY_INSTALL_DIRECTORY}/*/${CPACK_PINBALL_EXE}"
     "${CPACK_TEMPORARY_DIRECTORY}/*/${CPACK_PINBALL_EXE}")
list(REMOVE_DUPLICATES _exes)
if(NOT _exes)
  message(FATAL_ERROR "cpack_strip: no ${CPACK_PINBALL_EXE} under ${CPACK_TEMPORARY_INSTALL_DIRECTORY}")
endif()
foreach(exe ${_exes})
  execute_process(COMMAND ${CPACK_PINBALL_STRIP} --remove-section=.comment --remove-section=.note
                          --strip-unneeded ${exe}
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cpack_strip: strip ${exe} failed (${rc})")
  endif()
endforeach()
