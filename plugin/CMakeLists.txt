# CDSPH for LAMMPS as a standalone plugin, after LAMMPS's examples/plugins/CMakeLists.txt: builds
# cdsphplugin.so from ../src against the headers of a LAMMPS 4Feb2025 source tree, without
# building LAMMPS. Load it into a LAMMPS of that version built with PKG_PLUGIN and
# BUILD_SHARED_LIBS (and the same LAMMPS_SIZES, default smallbig):
#
#   cmake -S plugin -B build-plugin -DLAMMPS_SOURCE_DIR=/path/to/lammps-4Feb2025
#   cmake --build build-plugin                   # build-plugin/cdsphplugin.so
#   cmake --install build-plugin                 # $HOME/.local/lib/lammps/plugins/ by default
#   lmp -in deck.in                              # after 'plugin load .../cdsphplugin.so', or
#   LAMMPS_PLUGIN_PATH=$HOME/.local/lib/lammps/plugins lmp -in deck.in
#
# LAMMPS_SOURCE_DIR is the folder holding src/ and examples/plugins/ (whose LAMMPSInterfaceCXX.cmake
# gives the 'lammps' interface target: headers, MPI, integer sizes, OpenMP); without it the
# checkout's .cache/lammps/lammps-4Feb2025 (from scripts/setup.sh) is used when present.
cmake_minimum_required(VERSION 3.16)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are not allowed: use e.g. cmake -S plugin -B build-plugin")
endif()

project(cdsphplugin VERSION 0.1.0 LANGUAGES CXX)

get_filename_component(CDSPH_SRC "${CMAKE_CURRENT_SOURCE_DIR}/../src" ABSOLUTE)
set(_default "")
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/../.cache/lammps/lammps-4Feb2025/src/version.h")
  get_filename_component(_default "${CMAKE_CURRENT_SOURCE_DIR}/../.cache/lammps/lammps-4Feb2025" ABSOLUTE)
endif()
set(LAMMPS_SOURCE_DIR "${_default}" CACHE PATH "Top of the LAMMPS 4Feb2025 source tree (holds src/)")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/version.h"
   OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/examples/plugins/LAMMPSInterfaceCXX.cmake")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' is not a LAMMPS source tree with "
                      "src/version.h and examples/plugins/: pass -DLAMMPS_SOURCE_DIR=/path/to/lammps")
endif()
file(STRINGS "${LAMMPS_SOURCE_DIR}/src/version.h" _ver REGEX "LAMMPS_VERSION")
if(NOT _ver MATCHES "4 Feb 2025")
  message(WARNING "CDSPH is developed against LAMMPS 4 Feb 2025; ${LAMMPS_SOURCE_DIR} has ${_ver}")
endif()
set(LAMMPS_HEADER_DIR "${LAMMPS_SOURCE_DIR}/src")

# as examples/plugins: install into $HOME/.local unless a prefix is given (no root needed)
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX "$ENV{HOME}/.local" CACHE PATH "Default install path" FORCE)
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
if(NOT CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)

list(APPEND CMAKE_MODULE_PATH "${LAMMPS_SOURCE_DIR}/examples/plugins")
include(CheckIncludeFileCXX)
include(LAMMPSInterfaceCXX)
include(GNUInstallDirs)

# every style of the package (cdsph_plugin.cpp registers them)
file(GLOB CDSPH_SOURCES CONFIGURE_DEPENDS "${CDSPH_SRC}/[^.]*.cpp")
add_library(cdsphplugin MODULE ${CDSPH_SOURCES})
target_include_directories(cdsphplugin PRIVATE "${CDSPH_SRC}")
target_link_libraries(cdsphplugin PRIVATE lammps)
set_target_properties(cdsphplugin PROPERTIES PREFIX "" SUFFIX ".so")
if(CMAKE_SYSTEM_NAME STREQUAL Darwin)
  set_target_properties(cdsphplugin PROPERTIES LINK_FLAGS "-Wl,-undefined,dynamic_lookup")
else()
  set_target_properties(cdsphplugin PROPERTIES LINK_FLAGS "-rdynamic")
endif()

# a folder for LAMMPS_PLUGIN_PATH (LAMMPS loads every *plugin.so there at start-up)
install(TARGETS cdsphplugin LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/lammps/plugins")
