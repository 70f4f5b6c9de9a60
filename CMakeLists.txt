cmake_minimum_required(VERSION 3.25)
project(tecs VERSION 0.1.0 LANGUAGES C CXX)

# Tether Elevator/Crawler System flight-software prototype.
# Every folder below is one library or one set of executables; see docs/architecture.md.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# A compiler cache (ccache, when installed; -DTECS_CCACHE=OFF to go without, or pass a launcher of
# your own): of the trees CI builds (plain, ASan, TSan, fuzz), a unit is compiled again only when
# its input changed, in this clone or another one (paths under the source folder are hashed
# relative to it, and debug information names them relative to it too). The units using the
# tests' precompiled header are cached with the sloppiness ccache's manual asks for precompiled
# headers (docs/quality.md, CI's time).
option(TECS_CCACHE "Compile through ccache when it is installed" ON)
find_program(TECS_CCACHE_PROGRAM ccache)
if(TECS_CCACHE AND TECS_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(tecs_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_SLOPPINESS=pch_defines,time_macros
                    CCACHE_MAXSIZE=20G ${TECS_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${tecs_launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${tecs_launcher})
  add_compile_options(-fdebug-prefix-map=${PROJECT_SOURCE_DIR}=.)
endif()

# Warnings on and clean in our own code.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Sanitizers over every target (docs/quality.md): TECS_SANITIZE=address,undefined or thread.
# Any finding stops the program (no recovery), so a test that meets one fails.
set(TECS_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined or thread (empty: none)")
if(TECS_SANITIZE)
  add_compile_options(-fsanitize=${TECS_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${TECS_SANITIZE})
endif()
option(TECS_BENCHMARKS "Build the benchmarks" ON)
# libFuzzer targets (fuzz/, clang only): every library instrumented for coverage, with ASan and UBSan.
option(TECS_FUZZ "Build the fuzz targets (clang)" OFF)
if(TECS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TECS_FUZZ needs clang (libFuzzer): CXX=clang++ CC=clang cmake ... -DTECS_FUZZ=ON")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)

# Every executable in one folder, so the launcher finds its nodes beside itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

enable_testing()

add_subdirectory(core)
add_subdirectory(exec)
add_subdirectory(recording)  # MCAP: the plant records every run
add_subdirectory(plant)
add_subdirectory(controllers)
add_subdirectory(engine)    # the rules of a tick, written once
add_subdirectory(loop)
add_subdirectory(analysis)
add_subdirectory(sweep)     # tecs sweep: parametric studies, locally and on Slurm
add_subdirectory(idl)
add_subdirectory(security)  # DDS Security: keystores and each node's credentials
add_subdirectory(launch)    # launch plans, supervision, hosts
add_subdirectory(nodes)     # the node runtime and each node's library
add_subdirectory(conform)   # tecs conform: a node you bring, held to the contract
add_subdirectory(bridge)    # the live view (Foxglove WebSocket)
add_subdirectory(apps)
add_subdirectory(tests)
if(TECS_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TECS_FUZZ)
  add_subdirectory(fuzz)
endif()
