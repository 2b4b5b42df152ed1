cmake_minimum_required(VERSION 3.22)
project(peacock_bench LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PEACOCK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PEACOCK_WERROR "Treat warnings as errors" ON)
option(PEACOCK_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, with ASan + UBSan)" OFF)

# Every dependency is a Debian 12 package (scripts/install_deps.sh installs exactly these).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(benchmark REQUIRED)
find_package(GTest REQUIRED)
find_package(sdformat12 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp 5 REQUIRED)  # <mesh> collision geometry (env/mesh_file.cpp)
find_package(nlohmann_json 3 REQUIRED)  # header-only: reading episode.json back
# SLEEF (libsleef-dev) has no CMake package: its deterministic pure-C kernels stand in for
# glibc's CPU-dispatched libm (env/pinned_libm.cpp).
find_path(SLEEF_INCLUDE_DIR sleef.h REQUIRED)
find_library(SLEEF_LIBRARY sleef REQUIRED)
# tinyxml2 (libtinyxml2-dev), sdformat's XML parser: env/sdf_census.cpp reads the same tree.
find_path(TINYXML2_INCLUDE_DIR tinyxml2.h REQUIRED)
find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)

set(PEACOCK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2
    # GCC 12 reports false -Wrestrict positives inside libstdc++ string code at -O3 (GCC PR 105329).
    -Wno-restrict)
if(PEACOCK_WERROR)
  list(APPEND PEACOCK_WARNINGS -Werror)
endif()
# Same bits on every host (README "Determinism"): no fused multiply-add contraction, whatever
# -march a user adds; the default x86-64 baseline has no FMA to contract to anyway.
add_compile_options(-ffp-contract=off)
if(PEACOCK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # ASan instrumentation makes GCC 12 report false -Wmaybe-uninitialized inside libstdc++'s
  # std::regex/std::function (seen in env/world_loader.cpp); the plain build keeps the warning.
  list(APPEND PEACOCK_WARNINGS -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PEACOCK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PEACOCK_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # Every library is instrumented for coverage; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Third-party headers are system headers so their warnings do not drown ours.
add_library(peacock_third_party INTERFACE)
target_include_directories(peacock_third_party SYSTEM INTERFACE
  ${OCTOMAP_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS} ${EMBREE_INCLUDE_DIRS} ${TINYXML2_INCLUDE_DIR})
target_link_libraries(peacock_third_party INTERFACE
  Eigen3::Eigen ${OCTOMAP_LIBRARIES} fcl sdformat12::sdformat12 embree yaml-cpp assimp::assimp
  ${TINYXML2_LIBRARY})

# Every executable takes env/pinned_libm.cpp as an object (peacock_executable below): its sin,
# exp, pow, ... interpose glibc's CPU-dispatched ones for our code and every library loaded.
add_library(peacock_pinned_libm OBJECT env/pinned_libm.cpp)
target_include_directories(peacock_pinned_libm SYSTEM PRIVATE ${SLEEF_INCLUDE_DIR})
target_compile_options(peacock_pinned_libm PRIVATE ${PEACOCK_WARNINGS} -fno-builtin)
target_link_libraries(peacock_pinned_libm INTERFACE ${SLEEF_LIBRARY} ${CMAKE_DL_LIBS})

# An executable of the project: warnings, and the pinned libm linked in.
function(peacock_executable name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${PEACOCK_WARNINGS})
  target_link_libraries(${name} PRIVATE peacock_pinned_libm)
endfunction()

# The commit in every result's build info is read at build time (cmake/git_commit.cmake), so a
# build after a commit names that commit without reconfiguring.
set(PEACOCK_GIT_COMMIT_HEADER ${PROJECT_BINARY_DIR}/generated/peacock_git_commit.hpp)
set(PEACOCK_GIT_COMMIT_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DOUT=${PEACOCK_GIT_COMMIT_HEADER} -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake)
execute_process(COMMAND ${PEACOCK_GIT_COMMIT_COMMAND})
add_custom_target(peacock_git_commit ALL COMMAND ${PEACOCK_GIT_COMMIT_COMMAND}
  BYPRODUCTS ${PEACOCK_GIT_COMMIT_HEADER} VERBATIM)

function(peacock_library name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARGN})
  list(FILTER sources EXCLUDE REGEX "(_bench|_main|pinned_libm)\\.cpp$")
  if(NOT sources)  # a folder whose first source has not landed yet
    set(sources ${PROJECT_BINARY_DIR}/${name}_empty.cpp)
    file(WRITE ${sources} "")
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${PEACOCK_WARNINGS})
  target_compile_definitions(${name} PUBLIC PEACOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# Dependencies point one way: bench -> metrics, planners -> env.
peacock_library(peacock_env ${PROJECT_SOURCE_DIR}/env/*.cpp)
target_link_libraries(peacock_env PUBLIC peacock_third_party)

peacock_library(peacock_planners ${PROJECT_SOURCE_DIR}/planners/*.cpp)
target_link_libraries(peacock_planners PUBLIC peacock_env ${OMPL_LIBRARIES})

peacock_library(peacock_metrics ${PROJECT_SOURCE_DIR}/metrics/*.cpp)
target_link_libraries(peacock_metrics PUBLIC peacock_env)
# Only the build-info source includes the commit header, so a new commit recompiles one file.
add_dependencies(peacock_metrics peacock_git_commit)
target_include_directories(peacock_metrics PRIVATE ${PROJECT_BINARY_DIR}/generated)

# The episode runner and the CLI's commands; the executables below are thin mains over it.
peacock_library(peacock_runner ${PROJECT_SOURCE_DIR}/bench/*.cpp)
target_link_libraries(peacock_runner PUBLIC peacock_planners peacock_metrics CLI11::CLI11)

peacock_executable(peacock-bench bench/peacock_bench_main.cpp)
target_link_libraries(peacock-bench PRIVATE peacock_runner)

file(GLOB microbench_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*_bench.cpp)
if(microbench_sources)
  peacock_executable(peacock_microbench ${microbench_sources})
  target_link_libraries(peacock_microbench PRIVATE peacock_runner benchmark::benchmark_main)
endif()

enable_testing()
include(GoogleTest)
# One test binary per source folder; tests/<folder>/<name>_test.cpp tests <folder>/<name>.cpp.
foreach(folder env planners metrics bench)
  file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${folder}/*_test.cpp)
  if(test_sources)
    peacock_executable(${folder}_tests ${test_sources})
    target_link_libraries(${folder}_tests PRIVATE peacock_runner GTest::gtest_main GTest::gmock)
    target_compile_definitions(${folder}_tests PRIVATE
      PEACOCK_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
      PEACOCK_BENCH_EXE="$<TARGET_FILE:peacock-bench>")
    add_dependencies(${folder}_tests peacock-bench)
    gtest_discover_tests(${folder}_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# libFuzzer targets (README "Bad input and resource limits"): tests/fuzz/<name>_fuzz.cpp.
if(PEACOCK_FUZZ)
  file(GLOB fuzz_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/*_fuzz.cpp)
  foreach(source ${fuzz_sources})
    get_filename_component(name ${source} NAME_WE)
    peacock_executable(${name} ${source})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    # peacock_runner brings the planners and bench/ loaders; the env-only targets link it too.
    target_link_libraries(${name} PRIVATE peacock_runner)
  endforeach()
endif()
