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

# our styles, compiled into liblammps and lmp
file(GLOB CDSPH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/[^.]*.cpp")
file(GLOB CDSPH_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/[^.]*.h")
list(REMOVE_ITEM CDSPH_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/src/cdsph_plugin.cpp")
target_sources(lammps PRIVATE ${CDSPH_SOURCES})
target_include_directories(lammps PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
RegisterStyles("${CMAKE_CURRENT_SOURCE_DIR}/src")
GenerateStyleHeaders("${CMAKE_BINARY_DIR}/lammps/styles")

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
endif()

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
