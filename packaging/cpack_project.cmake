# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The pinball authors
# Read by cpack (CPACK_PROJECT_CONFIG_FILE, CMakeLists.txt) for each generator. A .deb is made
# only of the Debian layout: the plain layout's /usr/bin/pinball and pinball.6.gz would clash
# with Debian's own pinball package (Emilia Pinball).
if(CPACK_GENERATOR STREQUAL "DEB" AND NOT CPACK_PINBALL_DEBIAN_LAYOUT)
  message(FATAL_ERROR "cpack -G DEB: this build has the plain layout (bin/pinball), which "
                      "would clash with Debian's pinball package; configure a fresh build "
                      "folder with -DPINBALL_DEBIAN_LAYOUT=ON (docs/install.md)")
endif()
