# CDSPH for LAMMPS: builds LAMMPS 4Feb2025 with this package's styles compiled in.
#
#   cmake -S . -B build -G Ninja            (LAMMPS source from Debian's source archive, sha256-checked)
#   cmake -S . -B build -DLAMMPS_SOURCE_DIR=/path/to/lammps-4Feb2025   (your own checkout)
#
# The top level of a LAMMPS checkout is the folder that holds cmake/ and src/.
cmake_minimum_required(VERSION 3.16)
project(cdsph LANGUAGES CXX C)

set(CDSPH_LAMMPS_VERSION "20250204+dfsg.1")
set(CDSPH_LAMMPS_TARBALL "lammps_${CDSPH_LAMMPS_VERSION}.orig.tar.xz")
set(CDSPH_LAMMPS_SHA256 "3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7")
set(CDSPH_CACHE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/.cache/lammps" CACHE PATH
    "Where the LAMMPS source tarball is kept and unpacked")
set(LAMMPS_SOURCE_DIR "" CACHE PATH "Top of a LAMMPS 4Feb2025 checkout (empty: use Debian's source archive)")
option(CDSPH_BUILD_PLUGIN "Also build the styles as a LAMMPS plugin (cdsphplugin.so)" ON)

if(NOT LAMMPS_SOURCE_DIR)
  set(_tarball "${CDSPH_CACHE_DIR}/${CDSPH_LAMMPS_TARBALL}")
  if(NOT EXISTS "${_tarball}")
    message(STATUS "Fetching ${CDSPH_LAMMPS_TARBALL} from Debian's source archive")
    execute_process(COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/scripts/fetch_lammps.sh" "${CDSPH_CACHE_DIR}"
                    RESULT_VARIABLE _rc)
    if(NOT _rc EQUAL 0 OR NOT EXISTS "${_tarball}")
      message(FATAL_ERROR "Could not fetch ${CDSPH_LAMMPS_TARBALL}; run scripts/fetch_lammps.sh as root, "
                          "or pass -DLAMMPS_SOURCE_DIR=/path/to/lammps")
    endif()
  endif()
  file(SHA256 "${_tarball}" _sum)
  if(NOT _sum STREQUAL CDSPH_LAMMPS_SHA256)
    message(FATAL_ERROR "sha256 mismatch for ${_tarball}:\n  got      ${_sum}\n  expected ${CDSPH_LAMMPS_SHA256}")
  endif()
  set(_unpacked "${CDSPH_CACHE_DIR}/lammps-4Feb2025")
  if(NOT EXISTS "${_unpacked}/cmake/CMakeLists.txt")
    message(STATUS "Unpacking ${CDSPH_LAMMPS_TARBALL}")
    file(ARCHIVE_EXTRACT INPUT "${_tarball}" DESTINATION "${CDSPH_CACHE_DIR}")
  endif()
  set(LAMMPS_SOURCE_DIR "${_unpacked}" CACHE PATH "" FORCE)
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt" OR NOT EXISTS "${LAMMPS_SOURCE_DIR}/src/version.h")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} is not the top of a LAMMPS checkout")
endif()
file(STRINGS "${LAMMPS_SOURCE_DIR}/src/version.h" _ver REGEX "LAMMPS_VERSION")
if(NOT _ver MATCHES "4 Feb 2025")
  message(WARNING "CDSPH is developed against LAMMPS 4 Feb 2025; ${LAMMPS_SOURCE_DIR} has ${_ver}")
endif()
set(CDSPH_LAMMPS_DIR "${LAMMPS_SOURCE_DIR}")

# LAMMPS configuration this package needs; users may override on the command line.
set(BUILD_MPI ON CACHE BOOL "")
set(BUILD_SHARED_LIBS ON CACHE BOOL "")
set(BUILD_OMP OFF CACHE BOOL "")
set(PKG_SPH ON CACHE BOOL "")
set(PKG_MACHDYN ON CACHE BOOL "")
set(PKG_GRANULAR ON CACHE BOOL "")
set(PKG_PLUGIN ON CACHE BOOL "")
set(DOWNLOAD_EIGEN3 OFF CACHE BOOL "")
set(DOWNLOAD_POTENTIALS OFF CACHE BOOL "")
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "")
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}" CACHE STRING "")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}" CACHE STRING "")
endif()

add_subdirectory("${CDSPH_LAMMPS_DIR}/cmake" lammps)
include(GNUInstallDirs)

# our styles, compiled into liblammps and lmp
file(GLOB CDSPH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/[^.]*.cpp")
file(GLOB CDSPH_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/[^.]*.h")
list(REMOVE_ITEM CDSPH_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/src/cdsph_plugin.cpp")
target_sources(lammps PRIVATE ${CDSPH_SOURCES})
target_include_directories(lammps PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
RegisterStyles("${CMAKE_CURRENT_SOURCE_DIR}/src")
GenerateStyleHeaders("${CMAKE_BINARY_DIR}/lammps/styles")

# 'lmp -h' (and the library's installed_packages) list CDSPH beside LAMMPS's packages: LAMMPS's
# cmake wrote lmpinstalledpkgs.h from its own package list; write it again the same way (sorted,
# copy_if_different) with CDSPH added
set(_pkgheader "${CMAKE_BINARY_DIR}/lammps/styles/lmpinstalledpkgs.h")
file(STRINGS "${_pkgheader}" _pkgs REGEX "^  \"")
string(REGEX REPLACE "[ \",]" "" _pkgs "${_pkgs}")
list(APPEND _pkgs CDSPH)
list(REMOVE_DUPLICATES _pkgs)
list(SORT _pkgs)
set(_temp "#ifndef LMP_INSTALLED_PKGS_H\n#define LMP_INSTALLED_PKGS_H\n")
set(_temp "${_temp}const char * LAMMPS_NS::LAMMPS::installed_packages[] =  {\n")
foreach(_pkg ${_pkgs})
  set(_temp "${_temp}  \"${_pkg}\",\n")
endforeach()
set(_temp "${_temp}  NULL\n};\n#endif\n\n")
file(WRITE "${_pkgheader}.cdsph.tmp" "${_temp}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_pkgheader}.cdsph.tmp" "${_pkgheader}")

# put lmp and liblammps at the top of the build folder (build/lmp)
set_target_properties(lmp lammps PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}"
                                            LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

# the same styles as a plugin, for a user's own LAMMPS 4Feb2025 built with PLUGIN
if(CDSPH_BUILD_PLUGIN AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/cdsph_plugin.cpp")
  add_library(cdsphplugin MODULE "${CMAKE_CURRENT_SOURCE_DIR}/src/cdsph_plugin.cpp" ${CDSPH_SOURCES})
  target_include_directories(cdsphplugin PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src" "${CDSPH_LAMMPS_DIR}/src")
  target_compile_definitions(cdsphplugin PRIVATE LAMMPS_SMALLBIG)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(cdsphplugin PRIVATE MPI::MPI_CXX)
  set_target_properties(cdsphplugin PROPERTIES PREFIX "" SUFFIX ".so" LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
  add_dependencies(cdsphplugin lammps)
  # a folder for LAMMPS_PLUGIN_PATH (LAMMPS loads every *plugin.so there at start-up)
  install(TARGETS cdsphplugin LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}/lammps/plugins"
          COMPONENT cdsph)
endif()
# the decks with their READMEs and reference logs, for the cdsph Python package of a non-editable
# install (CDSPH_INPUTS=<prefix>/share/cdsph/lammps-inputs). 'cmake --install build' installs
# LAMMPS (lmp, liblammps, headers, potentials) and these; '--component cdsph' only these two.
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/lammps-inputs" DESTINATION "${CMAKE_INSTALL_DATADIR}/cdsph"
        COMPONENT cdsph FILES_MATCHING PATTERN "*.in" PATTERN "*.inc" PATTERN "README.md" PATTERN "log.*.g++.*")

# unit tests of the sub-models (src/cdsph_*.h) with GoogleTest, as LAMMPS' unittest/ does:
# build/cdsph_unit, run by tests/test_submodels.py
find_package(GTest QUIET)
if(GTest_FOUND)
  add_executable(cdsph_unit "${CMAKE_CURRENT_SOURCE_DIR}/tests/unit/test_submodels.cpp")
  target_include_directories(cdsph_unit PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src" "${CDSPH_LAMMPS_DIR}/src")
  target_link_libraries(cdsph_unit PRIVATE lammps GTest::gtest GTest::gtest_main)
  set_target_properties(cdsph_unit PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
else()
  message(STATUS "GoogleTest not found: build/cdsph_unit (sub-model unit tests) is not built")
endif()
