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
option(PEACOCK_CCACHE "Compile through ccache when it is installed" ON)

# ccache returns the object a compiler would write for the same preprocessed source and flags,
# so results are unchanged; scripts/test.sh sets CCACHE_BASEDIR so clones in other folders share.
find_program(PEACOCK_CCACHE_PROGRAM ccache)
if(PEACOCK_CCACHE AND PEACOCK_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PEACOCK_CCACHE_PROGRAM})
endif()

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
find_package(assimp 5 REQUIRED)  # <mesh> collision geometry (env/world/mesh_file.cpp)
find_package(nlohmann_json 3 REQUIRED)  # header-only: reading episode.json back
# SLEEF (libsleef-dev) has no CMake package: its deterministic pure-C kernels stand in for
# glibc's CPU-dispatched libm (env/core/pinned_libm.cpp).
find_path(SLEEF_INCLUDE_DIR sleef.h REQUIRED)
find_library(SLEEF_LIBRARY sleef REQUIRED)
# tinyxml2 (libtinyxml2-dev), sdformat's XML parser: env/world/sdf_census.cpp reads the same tree.
find_path(TINYXML2_INCLUDE_DIR tinyxml2.h REQUIRED)
find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)

set(PEACOCK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2)
# GCC 12 reports false -Wrestrict positives inside libstdc++ string code at -O3 (GCC PR 105329);
# clang has no such warning and would report the option as unknown.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND PEACOCK_WARNINGS -Wno-restrict)
endif()
if(PEACOCK_WERROR)
  list(APPEND PEACOCK_WARNINGS -Werror)
endif()
# Same bits on every host (docs/determinism.md "Determinism"): no fused multiply-add contraction, whatever
# -march a user adds; the default x86-64 baseline has no FMA to contract to anyway.
add_compile_options(-ffp-contract=off)
if(PEACOCK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # ASan instrumentation makes GCC 12 report false -Wmaybe-uninitialized inside libstdc++'s
  # std::regex/std::function (seen in env/world/world_loader.cpp); the plain build keeps the warning.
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

# The Python module (bench/python/, docs/python.md "Building"): built when pybind11 and numpy
# are found, in plain builds only. An ASan build's extension cannot load into the stock python3,
# and an embedded interpreter's allocations read as leaks (docs/python.md "Sanitizer builds").
# The module links the static libraries into a shared object, so they are compiled as PIC.
set(PEACOCK_PYTHON OFF)
if(PEACOCK_SANITIZE OR PEACOCK_FUZZ)
  message(STATUS "Python module: off in sanitizer and fuzz builds; its tests are not registered")
else()
  # Debian's python3 has python3-numpy and python3-pybind11; a pyenv shim first on PATH may not.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  set(PYBIND11_FINDPYTHON ON)  # pybind11 takes the Python3 found here
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND AND Python3_NumPy_FOUND)
    set(PEACOCK_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
    message(STATUS "Python module: on (pybind11 ${pybind11_VERSION}, Python ${Python3_VERSION})")
  else()
    message(STATUS "Python module: not built: pybind11 (pybind11-dev) or numpy (python3-numpy) "
      "not found; its tests skip, and fail under PEACOCK_CI=1")
  endif()
endif()

# Third-party headers are system headers so their warnings do not drown ours.
add_library(peacock_third_party INTERFACE)
target_include_directories(peacock_third_party SYSTEM INTERFACE
  ${OCTOMAP_INCLUDE_DIRS} ${OMPL_INCLUDE_DIRS} ${EMBREE_INCLUDE_DIRS} ${TINYXML2_INCLUDE_DIR})
target_link_libraries(peacock_third_party INTERFACE
  Eigen3::Eigen ${OCTOMAP_LIBRARIES} fcl sdformat12::sdformat12 embree yaml-cpp assimp::assimp
  ${TINYXML2_LIBRARY})

# Every executable takes env/core/pinned_libm.cpp as an object (peacock_executable below): its sin,
# exp, pow, ... interpose glibc's CPU-dispatched ones for our code and every library loaded.
add_library(peacock_pinned_libm OBJECT env/core/pinned_libm.cpp)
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

# A library is one folder. Its include root (build/include_roots/<library>) holds only a link
# to that folder, and a target sees the roots of what it links: "env/world/world.hpp" does not
# resolve in a planner, nor "planners/planner.hpp" in env/ (tests/layering proves both).
function(peacock_library name folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/*.cpp)
  # A program's main is not its library's; the pinned libm goes into every executable instead.
  list(FILTER sources EXCLUDE REGEX "(_main|pinned_libm)\\.cpp$")
  set(root ${PROJECT_BINARY_DIR}/include_roots/${name})
  get_filename_component(parent ${root}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${root}/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${root})
  target_compile_options(${name} PRIVATE ${PEACOCK_WARNINGS})
  target_compile_definitions(${name} PUBLIC PEACOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PUBLIC peacock_third_party)
endfunction()

# Layers, lowest first; each links only what it includes (docs/design.md "Layers").
# env/: the simulated world and what every layer above shares.
peacock_library(peacock_env_core env/core)
peacock_library(peacock_env_trajectory env/trajectory)
target_link_libraries(peacock_env_trajectory PUBLIC peacock_env_core)
peacock_library(peacock_env_map env/map)
target_link_libraries(peacock_env_map PUBLIC peacock_env_core)
peacock_library(peacock_env_sensor_params env/sensor_params)
target_link_libraries(peacock_env_sensor_params PUBLIC peacock_env_core)
peacock_library(peacock_env_vehicle env/vehicle)
target_link_libraries(peacock_env_vehicle PUBLIC peacock_env_trajectory)
peacock_library(peacock_env_scenario env/scenario)
target_link_libraries(peacock_env_scenario PUBLIC peacock_env_sensor_params peacock_env_map
  peacock_env_vehicle)
# The ground truth: only the episode core (bench/sim) and the reports' host record see it.
peacock_library(peacock_env_world env/world)
target_link_libraries(peacock_env_world PUBLIC peacock_env_core)
peacock_library(peacock_env_sensors env/sensors)
target_link_libraries(peacock_env_sensors PUBLIC peacock_env_world peacock_env_map
  peacock_env_sensor_params)

# Planners see the map, the trajectories, the vehicle's state and the sensors' settings.
peacock_library(peacock_planners planners)
target_link_libraries(peacock_planners PUBLIC peacock_env_map peacock_env_trajectory
  peacock_env_sensor_params ${OMPL_LIBRARIES})

# metrics/: records and files, the collectors that fill them, statistics, reports.
peacock_library(peacock_metrics_stats metrics/stats)
peacock_library(peacock_metrics_io metrics/io)
target_link_libraries(peacock_metrics_io PUBLIC peacock_env_scenario
  PRIVATE peacock_env_sensors)  # host_info names Embree's ISA
# Only the build-info source includes the commit header, so a new commit recompiles one file.
add_dependencies(peacock_metrics_io peacock_git_commit)
target_include_directories(peacock_metrics_io PRIVATE ${PROJECT_BINARY_DIR}/generated)
peacock_library(peacock_metrics_collectors metrics/collectors)
target_link_libraries(peacock_metrics_collectors PUBLIC peacock_metrics_io)
peacock_library(peacock_metrics_report metrics/report)
target_link_libraries(peacock_metrics_report PUBLIC peacock_metrics_collectors
  peacock_metrics_stats)

# bench/: the episode core, the suite engine over it, and the CLI over both.
peacock_library(peacock_sim bench/sim)
target_link_libraries(peacock_sim PUBLIC peacock_planners peacock_metrics_collectors
  peacock_env_scenario peacock_env_sensors)
peacock_library(peacock_suite bench/suite)
target_link_libraries(peacock_suite PUBLIC peacock_sim peacock_metrics_report)
peacock_library(peacock_cli bench/cli)
target_link_libraries(peacock_cli PUBLIC peacock_suite CLI11::CLI11)

# bench/python/: the extension peacock_bench._peacock and its package, into build/python
# (PYTHONPATH=build/python). pinned_libm is linked in, bound to the module's own calls
# (-Bsymbolic), as into every executable (docs/python.md "Determinism").
set(PEACOCK_PYTHON_PATH "")
set(PEACOCK_PYTHON_EXE "")
if(PEACOCK_PYTHON)
  set(PEACOCK_PYTHON_EXE ${Python3_EXECUTABLE})
  set(PEACOCK_PYTHON_PATH ${PROJECT_BINARY_DIR}/python)
  pybind11_add_module(peacock_python_module MODULE
    bench/python/peacock_module.cpp bench/python/python_planner.cpp)
  set_target_properties(peacock_python_module PROPERTIES OUTPUT_NAME _peacock
    LIBRARY_OUTPUT_DIRECTORY ${PEACOCK_PYTHON_PATH}/peacock_bench)
  # GCC 12 at -O2 without pybind11's LTO (RelWithDebInfo) reports false null-dereference and
  # maybe-uninitialized warnings inside libstdc++ and Eigen as pybind11's casters inline them.
  target_compile_options(peacock_python_module PRIVATE ${PEACOCK_WARNINGS}
    $<$<CXX_COMPILER_ID:GNU>:-Wno-null-dereference -Wno-maybe-uninitialized>)
  target_include_directories(peacock_python_module PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(peacock_python_module PRIVATE peacock_sim peacock_pinned_libm)
  # -flto=auto: pybind11's -flto link otherwise runs its LTRANS jobs serially and says so.
  target_link_options(peacock_python_module PRIVATE -Wl,-Bsymbolic
    $<$<CXX_COMPILER_ID:GNU>:-flto=auto>)
  file(GLOB peacock_python_files CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/bench/python/peacock_bench/*.py)
  foreach(file ${peacock_python_files})
    get_filename_component(name ${file} NAME)
    add_custom_command(TARGET peacock_python_module POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${PEACOCK_PYTHON_PATH}/peacock_bench/${name})
  endforeach()
endif()

# In a Python process the shared libraries (OctoMap, FCL, OMPL) resolve sin, exp, ... in the
# python3 program's scope, where glibc's CPU-dispatched libm comes first: the pinned libm as a
# shared library, preloaded (LD_PRELOAD), puts SLEEF's kernels there too (docs/python.md
# "Determinism"). The runner below, the Python tests and the docs' commands preload it.
set(PEACOCK_PINNED_LIBM_PRELOAD "")
if(PEACOCK_PYTHON)
  add_library(peacock_pinned_libm_preload SHARED env/core/pinned_libm.cpp)
  target_include_directories(peacock_pinned_libm_preload SYSTEM PRIVATE ${SLEEF_INCLUDE_DIR})
  target_compile_options(peacock_pinned_libm_preload PRIVATE ${PEACOCK_WARNINGS} -fno-builtin)
  target_link_libraries(peacock_pinned_libm_preload PRIVATE ${SLEEF_LIBRARY})
  set_target_properties(peacock_pinned_libm_preload PROPERTIES OUTPUT_NAME peacock_pinned_libm
    LIBRARY_OUTPUT_DIRECTORY ${PEACOCK_PYTHON_PATH})
  add_dependencies(peacock_python_module peacock_pinned_libm_preload)
  set(PEACOCK_PINNED_LIBM_PRELOAD ${PEACOCK_PYTHON_PATH}/libpeacock_pinned_libm.so)
endif()

# The suite engine runs a Python planner's episodes in build/python/peacock-python-episode.
set(PEACOCK_PYTHON_RUNNER "")
if(PEACOCK_PYTHON)
  set(PEACOCK_PYTHON_RUNNER ${PEACOCK_PYTHON_PATH}/peacock-python-episode)
  file(WRITE ${PEACOCK_PYTHON_RUNNER} "#!/bin/sh\n# Generated by CMakeLists.txt: a suite episode of a Python planner (docs/python.md).\n"
    "LD_PRELOAD=\"${PEACOCK_PINNED_LIBM_PRELOAD}\${LD_PRELOAD:+:\$LD_PRELOAD}\" PYTHONPATH=\"${PEACOCK_PYTHON_PATH}\${PYTHONPATH:+:\$PYTHONPATH}\" exec \"${Python3_EXECUTABLE}\" -m peacock_bench.episode_main \"\$@\"\n")
  file(CHMOD ${PEACOCK_PYTHON_RUNNER} PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE
    GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endif()
target_compile_definitions(peacock_suite PRIVATE PEACOCK_PYTHON_EXE="${PEACOCK_PYTHON_EXE}"
  PEACOCK_PYTHON_PATH="${PEACOCK_PYTHON_PATH}" PEACOCK_PYTHON_RUNNER="${PEACOCK_PYTHON_RUNNER}")

peacock_executable(peacock-bench bench/cli/peacock_bench_main.cpp)
target_link_libraries(peacock-bench PRIVATE peacock_cli)

file(GLOB microbench_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/micro/*_bench.cpp)
peacock_executable(peacock_microbench ${microbench_sources})
target_link_libraries(peacock_microbench PRIVATE peacock_cli benchmark::benchmark_main)
# The top layer (microbenchmarks, tests, fuzz targets) may include anything in the tree.
target_include_directories(peacock_microbench PRIVATE ${PROJECT_SOURCE_DIR})

enable_testing()
include(GoogleTest)
# One test binary per source folder; tests/<folder>/<name>_test.cpp tests <folder>/<name>.cpp.
foreach(folder env planners metrics bench repository)
  file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${folder}/*_test.cpp)
  if(PEACOCK_SANITIZE OR PEACOCK_FUZZ)  # the module is not built there (see above)
    list(FILTER test_sources EXCLUDE REGEX "/tests/bench/python/")
  endif()
  if(test_sources)
    peacock_executable(${folder}_tests ${test_sources})
    target_link_libraries(${folder}_tests PRIVATE peacock_cli GTest::gtest_main GTest::gmock)
    target_include_directories(${folder}_tests PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${folder}_tests PRIVATE
      PEACOCK_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
      PEACOCK_BENCH_EXE="$<TARGET_FILE:peacock-bench>"
      PEACOCK_PYTHON_PATH="${PEACOCK_PYTHON_PATH}" PEACOCK_PYTHON_EXE="${PEACOCK_PYTHON_EXE}"
      PEACOCK_PINNED_LIBM_PRELOAD="${PEACOCK_PINNED_LIBM_PRELOAD}")
    add_dependencies(${folder}_tests peacock-bench)
    if(PEACOCK_PYTHON)
      add_dependencies(${folder}_tests peacock_python_module)
    endif()
    # One label per test (docs/ci.md): unit (the libraries' tests), integration (bench's:
    # episodes through the CLI), slow (integration tests of seconds: the suite engine's, input
    # mutation). ctest -L unit runs the unit tests alone, ctest -LE slow all but the slow.
    if(folder STREQUAL "bench")
      gtest_discover_tests(${folder}_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
        DISCOVERY_TIMEOUT 60 TEST_FILTER "-SuiteRunnerTest.*:InputMutation.*"
        PROPERTIES LABELS integration)
      gtest_discover_tests(${folder}_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
        DISCOVERY_TIMEOUT 60 TEST_FILTER "SuiteRunnerTest.*:InputMutation.*"
        PROPERTIES LABELS slow)
    else()
      gtest_discover_tests(${folder}_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
        DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
    endif()
  endif()
endforeach()

# Layering probes: each compiles one source of tests/layering against one library's include
# view; a refused probe passes when the compiler cannot find the header it names.
function(peacock_layering_probe test_name source library refused_header)
  add_library(layering_${source} OBJECT EXCLUDE_FROM_ALL tests/layering/${source}.cpp)
  target_link_libraries(layering_${source} PRIVATE ${library})
  add_test(NAME Layering.${test_name}
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target layering_${source})
  # One build of the tree at a time (ninja does not lock its log).
  set_tests_properties(Layering.${test_name} PROPERTIES RESOURCE_LOCK peacock_build_tree
    LABELS unit)
  if(refused_header)
    set_tests_properties(Layering.${test_name} PROPERTIES PASS_REGULAR_EXPRESSION
      "${refused_header}: No such file or directory|'${refused_header}' file not found")
  endif()
endfunction()
peacock_layering_probe(PlannersIncludeTheMapAndSensorSettings planner_includes_map peacock_planners "")
peacock_layering_probe(PlannersCannotIncludeTheWorld planner_includes_world peacock_planners
  env/world/world.hpp)
peacock_layering_probe(PlannersCannotIncludeTheRayCaster planner_includes_ray_caster peacock_planners
  env/sensors/depth_camera.hpp)
peacock_layering_probe(EnvCannotIncludePlanners env_includes_planner peacock_env_scenario
  planners/planner.hpp)
peacock_layering_probe(MetricsCannotIncludeBench metrics_includes_bench peacock_metrics_report
  bench/sim/episode_runner.hpp)

# libFuzzer targets (docs/bad_input.md "Bad input and resource limits"): tests/fuzz/<name>_fuzz.cpp.
if(PEACOCK_FUZZ)
  file(GLOB fuzz_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/*_fuzz.cpp)
  foreach(source ${fuzz_sources})
    get_filename_component(name ${source} NAME_WE)
    peacock_executable(${name} ${source})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    # peacock_cli brings the planners and bench/ loaders; the env-only targets link it too.
    target_link_libraries(${name} PRIVATE peacock_cli)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  endforeach()
endif()
