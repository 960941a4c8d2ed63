cmake_minimum_required(VERSION 3.22)
# C: the planner ABI's example plugin is plain C (src/plugin/examples).
project(ranav_bench VERSION 0.1.0 LANGUAGES C CXX)

# ---- build settings -------------------------------------------------------
# Determinism: no FMA contraction, never -ffast-math. Release is -O2.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-ffp-contract=off -Wall -Wextra -Wno-unused-parameter)

option(RANAV_BUILD_TESTS "Build the Catch2 test suite" ON)
option(RANAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(RANAV_SANITIZE)
  # -O1, as the sanitizers' documentation advises: UBSan's checks at -O2 made
  # this build 40 % slower to compile (the JSON readers 25 s a file against
  # 15 s) for tests that run a few seconds longer at -O1.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets in tests/fuzz (clang only; never part of the default build).
option(RANAV_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(RANAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RANAV_FUZZ=ON needs clang: -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(third_party/Dependencies.cmake)

# ---- generated headers ----------------------------------------------------
# The scenario schema is compiled into the binary so that `ranav` validates
# scenarios wherever it runs from.
set(RANAV_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/scenarios/schema.json)
if(EXISTS ${CMAKE_SOURCE_DIR}/scenarios/schema.json)
  file(READ ${CMAKE_SOURCE_DIR}/scenarios/schema.json RANAV_SCHEMA_TEXT)
else()
  set(RANAV_SCHEMA_TEXT "{}")
endif()
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE RANAV_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT RANAV_GIT_REVISION)
  set(RANAV_GIT_REVISION "unknown")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" RANAV_BUILD_TYPE_UPPER)
set(RANAV_COMPILE_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${RANAV_BUILD_TYPE_UPPER}} -ffp-contract=off")
# Where an installed ranav finds its runtime modules, relative to its own folder.
include(GNUInstallDirs)
file(RELATIVE_PATH RANAV_MODULE_DIR_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/ranav)
configure_file(src/app/build_info.hpp.in ${RANAV_GENERATED_DIR}/ranav/build_info.hpp @ONLY)
configure_file(src/scenario/schema_json.hpp.in ${RANAV_GENERATED_DIR}/ranav/schema_json.hpp @ONLY)
# The exec planner protocol's schema, checked against every reply.
file(READ ${CMAKE_SOURCE_DIR}/src/plugin/exec_protocol.schema.json RANAV_EXEC_SCHEMA_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/plugin/exec_protocol.schema.json)
configure_file(src/plugin/exec_protocol_schema.hpp.in ${RANAV_GENERATED_DIR}/ranav/exec_protocol_schema.hpp @ONLY)
# The planner ABI as plugins include it, <ranav/ranav_planner.h>, in this build and installed.
configure_file(src/plugin/ranav_planner.h ${RANAV_GENERATED_DIR}/ranav/ranav_planner.h COPYONLY)

# ---- precompiled headers ----------------------------------------------------
# Precompiled system headers. Eigen and nlohmann/json reach almost every
# translation unit through common/ and cost about 4 s of its compile time
# (of ~6 s for a typical file); parsed once here and reused by every
# library and test built with the same flags. GCC only (clang's validation of
# command-line macros is stricter); -Winvalid-pch says when one is not used.
option(RANAV_PCH "Precompile the system headers shared by every module" ON)
if(RANAV_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(RANAV_PCH_HEADERS <Eigen/Core> <Eigen/Dense> <nlohmann/json.hpp> <algorithm> <cmath> <functional>
      <map> <memory> <optional> <string> <vector>)
  file(WRITE ${CMAKE_BINARY_DIR}/ranav_pch.cpp "")
  add_library(ranav_pch OBJECT ${CMAKE_BINARY_DIR}/ranav_pch.cpp)
  target_link_libraries(ranav_pch PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_precompile_headers(ranav_pch PRIVATE ${RANAV_PCH_HEADERS})
  add_compile_options(-Winvalid-pch)
endif()
# A target reuses ranav_pch, or with extra headers (its own flags, e.g.
# torch's) or OWN (position-independent code) precompiles its own set.
function(ranav_use_pch target)
  if(NOT TARGET ranav_pch)
    return()
  endif()
  cmake_parse_arguments(P "OWN" "" "" ${ARGN})
  if(P_OWN OR P_UNPARSED_ARGUMENTS)
    target_precompile_headers(${target} PRIVATE ${RANAV_PCH_HEADERS} ${P_UNPARSED_ARGUMENTS})
  else()
    target_precompile_headers(${target} REUSE_FROM ranav_pch)
  endif()
endfunction()


# ---- modules ----------------------------------------------------------------
# One library per stage folder; a folder's .cpp files are globbed so that a
# new file needs no edit here, except those of a folder inside it that is a
# module of its own (declared first). A folder with headers only is an
# INTERFACE library; OBJECT makes position-independent objects, for a
# runtime module. Dependencies follow the data flow and must stay acyclic;
# tests/layering checks that every #include follows them too. HEADERS: modules
# whose headers (types, parameter tables) this one includes without linking
# their code, which a runtime module holds (they count as DEPS for the
# layering).
function(ranav_glob_own out dir property)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
  get_property(declared GLOBAL PROPERTY ${property})
  foreach(d ${declared})
    string(FIND "${d}" "${dir}/" at)
    if(at EQUAL 0)
      list(FILTER srcs EXCLUDE REGEX "^${CMAKE_SOURCE_DIR}/${d}/")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY ${property} ${dir})
  set(${out} ${srcs} PARENT_SCOPE)
endfunction()

function(ranav_module name dir)
  cmake_parse_arguments(M "OBJECT" "" "DEPS;HEADERS;PCH" ${ARGN})
  ranav_glob_own(srcs ${dir} RANAV_MODULE_DIRS)
  if(srcs)
    if(M_OBJECT)
      add_library(ranav_${name} OBJECT ${srcs})
      set_target_properties(ranav_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    else()
      add_library(ranav_${name} STATIC ${srcs})
      set_property(GLOBAL APPEND PROPERTY RANAV_STATIC_MODULES ranav_${name})
    endif()
    target_include_directories(ranav_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR} ${RANAV_GENERATED_DIR})
    target_link_libraries(ranav_${name} PUBLIC ${M_DEPS})
    if(M_OBJECT)
      ranav_use_pch(ranav_${name} OWN ${M_PCH})
    else()
      ranav_use_pch(ranav_${name} ${M_PCH})
    endif()
  else()
    add_library(ranav_${name} INTERFACE)
    target_include_directories(ranav_${name} INTERFACE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR} ${RANAV_GENERATED_DIR})
    target_link_libraries(ranav_${name} INTERFACE ${M_DEPS})
  endif()
endfunction()

# A runtime module (src/app/runtime_module.hpp): lib<name>.so beside
# build/ranav, opened by ranav when a command first needs it, so that the
# libraries it links (libtorch; OpenCV and OSMesa: 0.6 s and 200 MB at
# start-up) are not loaded by the commands that never use them. It holds the
# OBJECTS of the given OBJECT modules and links LIBS; ranav's own symbols
# come from the executable (ENABLE_EXPORTS), so they exist once per process.
function(ranav_runtime_module name)
  cmake_parse_arguments(M "" "EXCLUDE" "OBJECTS;LIBS" ${ARGN})
  add_library(${name} MODULE)
  # EXCLUDE: a regular expression of further object files to leave out.
  set(excluded "${RANAV_EXECUTABLE_OBJECTS}")
  if(M_EXCLUDE)
    set(excluded "${excluded}|${M_EXCLUDE}")
  endif()
  foreach(o IN LISTS M_OBJECTS)
    target_sources(${name} PRIVATE $<FILTER:$<TARGET_OBJECTS:${o}>,EXCLUDE,${excluded}>)
  endforeach()
  target_link_libraries(${name} PRIVATE ${M_LIBS})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                        INSTALL_RPATH_USE_LINK_PATH ON)
  add_dependencies(ranav ${name})
endfunction()

ranav_module(common      src/common      DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
ranav_module(scenario    src/scenario    DEPS ranav_common)
ranav_module(world       src/world       DEPS ranav_scenario box2d::box2d)
# Box2D's wall-clock profile timer is replaced by src/world/box2d_profile_timer.cpp;
# nothing calls into that file, so every program linking the world asks for it.
target_link_options(ranav_world INTERFACE "LINKER:--undefined=_ZN7b2Timer5ResetEv")
ranav_module(sensing     src/sensing     DEPS ranav_world)
ranav_module(risk        src/risk        DEPS ranav_common)
ranav_module(perception  src/perception  DEPS ranav_sensing ranav_risk)
ranav_module(trajectory  src/trajectory  DEPS ranav_common lbfgspp)
ranav_module(control     src/control     DEPS ranav_trajectory)
ranav_module(metrics     src/metrics     DEPS ranav_common)
ranav_module(search      src/search      DEPS ranav_common ranav_risk)
ranav_module(planning    src/planning    DEPS ranav_sensing ranav_perception ranav_risk ranav_trajectory ranav_search)
ranav_module(pathbench   src/pathbench   DEPS ranav_search ranav_risk Threads::Threads)
# baselines/: the closed-loop methods compared against RA-Nav.
ranav_module(grid_planner baselines/grid_planner DEPS ranav_planning ranav_search)
ranav_module(astar       baselines/astar DEPS ranav_grid_planner)
ranav_module(dstar       baselines/dstar DEPS ranav_grid_planner)
ranav_module(straight    baselines/straight DEPS ranav_planning)
ranav_module(ego         baselines/ego   DEPS ranav_planning)
ranav_module(plugin      src/plugin      DEPS ranav_planning ranav_trajectory ${CMAKE_DL_LIBS})
ranav_module(sim         src/sim         DEPS ranav_world ranav_sensing ranav_planning ranav_control ranav_metrics
                                              ranav_straight ranav_ego ranav_astar ranav_dstar ranav_plugin Threads::Threads)
ranav_module(suite       src/suite       DEPS ranav_world ranav_metrics ranav_search)
# render/ (OpenCV, OSMesa) and src/completion/ (libtorch) are built as
# position-independent objects for the runtime modules ranav_figures and
# ranav_network below, not linked into ranav.
ranav_module(render      render OBJECT DEPS ranav_sim ${OpenCV_LIBS} PNG::PNG PkgConfig::OSMESA)
# The SSC data side (procedural scenes, ground truth, dataset files) reads
# the world; the network beside it does not.
ranav_module(completion_data src/completion/data DEPS ranav_world ranav_sensing ranav_perception ranav_metrics)
ranav_module(completion  src/completion OBJECT DEPS ranav_perception PCH <torch/torch.h>)
# Private: torch's headers and flags stay inside src/completion (its public
# header ssc_model.hpp has no torch), so nothing else recompiles with them.
target_link_libraries(ranav_completion PRIVATE torch)
# The commands of the runtime modules (src/app/figures, src/app/network),
# declared before app so that its glob leaves them out.
ranav_module(app_figures src/app/figures OBJECT DEPS ranav_app ranav_render PCH <CLI/CLI.hpp>)
ranav_module(app_network src/app/network OBJECT DEPS ranav_app ranav_completion PCH <CLI/CLI.hpp>)
# CLI11 is header-only and, with nlohmann/json, dominates the app's compile time.
ranav_module(app         src/app         DEPS ranav_sim ranav_metrics ranav_pathbench ranav_completion_data ranav_suite
                                              CLI11::CLI11 HEADERS ranav_render ranav_completion PCH <CLI/CLI.hpp>)
# The parameter tables of render/ and src/completion/ (`ranav params` prints
# them) use neither OpenCV nor torch: ranav holds them, and the modules use
# ranav's copy.
set(RANAV_EXECUTABLE_OBJECTS "/(render_params|lmscnet_params)\\.cpp\\.o$")
target_sources(ranav_app PRIVATE $<FILTER:$<TARGET_OBJECTS:ranav_render>,INCLUDE,${RANAV_EXECUTABLE_OBJECTS}>
                                 $<FILTER:$<TARGET_OBJECTS:ranav_completion>,INCLUDE,${RANAV_EXECUTABLE_OBJECTS}>)

add_executable(ranav src/main.cpp)
target_link_libraries(ranav PRIVATE ranav_app ${CMAKE_DL_LIBS})
# The runtime modules call into ranav's own libraries, which ranav exports
# (ENABLE_EXPORTS); whole archives, so that a function only a module calls
# is there too (a module that still lacks one fails to load, naming it).
get_property(ranav_static_modules GLOBAL PROPERTY RANAV_STATIC_MODULES)
string(REPLACE ";" "," ranav_static_modules "${ranav_static_modules}")
set_target_properties(ranav PROPERTIES ENABLE_EXPORTS ON
                      LINK_LIBRARY_OVERRIDE "WHOLE_ARCHIVE,${ranav_static_modules}")
# Two modules from the same objects: ranav_figures, the drawing other
# commands do (reproduce, pathbench, perceive, leaderboard), without the
# video and OpenCV's codec libraries (about 50 MB resident); and
# ranav_render_command, the command render with its videos.
ranav_runtime_module(ranav_figures OBJECTS ranav_render ranav_app_figures
                     EXCLUDE "/(video|cmd_render|render_command_entry)\\.cpp\\.o$"
                     LIBS opencv_core opencv_imgproc PNG::PNG PkgConfig::OSMESA)
ranav_runtime_module(ranav_render_command OBJECTS ranav_render ranav_app_figures EXCLUDE "/figures_entry\\.cpp\\.o$"
                     LIBS ${OpenCV_LIBS} PNG::PNG PkgConfig::OSMESA)
ranav_runtime_module(ranav_network OBJECTS ranav_completion ranav_app_network LIBS torch)

# ---- out-of-tree planners: the ABI header as a CMake package -------------------
# `cmake --install build --prefix P` installs ranav, the header and
# P/lib/cmake/ranav, so that a plugin finds it with find_package(ranav) and
# links ranav::planner (docs/plugins.md).
add_library(ranav_planner_abi INTERFACE)
target_include_directories(ranav_planner_abi INTERFACE $<BUILD_INTERFACE:${RANAV_GENERATED_DIR}>
                                                       $<INSTALL_INTERFACE:include>)
set_target_properties(ranav_planner_abi PROPERTIES EXPORT_NAME planner)
add_library(ranav::planner ALIAS ranav_planner_abi)
add_subdirectory(src/plugin/examples/straight)
set_target_properties(straight_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ranav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ranav_figures ranav_render_command ranav_network LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ranav)
install(TARGETS ranav_planner_abi EXPORT ranavTargets)
install(FILES src/plugin/ranav_planner.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ranav)
install(FILES src/plugin/exec_protocol.schema.json src/plugin/python/ranav_planner.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/ranav)
install(DIRECTORY src/plugin/examples src/plugin/python/examples DESTINATION ${CMAKE_INSTALL_DATADIR}/ranav)
install(EXPORT ranavTargets NAMESPACE ranav:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ranav)
configure_package_config_file(src/plugin/ranavConfig.cmake.in ${CMAKE_BINARY_DIR}/ranavConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ranav
                              PATH_VARS CMAKE_INSTALL_BINDIR CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ranavConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ranavConfig.cmake ${CMAKE_BINARY_DIR}/ranavConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ranav)

# ---- tests --------------------------------------------------------------------
# tests/ mirrors the source tree: tests/<stage>/ tests ranav_<stage>, one
# <unit or behaviour>_test.cpp each; tests/support/ holds the helpers that
# more than one test folder includes (header-only).
if(RANAV_BUILD_TESTS)
  enable_testing()
  add_library(ranav_catch_main STATIC tests/catch_main.cpp)
  target_link_libraries(ranav_catch_main PUBLIC Catch2::Catch2)
  target_compile_definitions(ranav_catch_main PUBLIC
    RANAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RANAV_BINARY="$<TARGET_FILE:ranav>")

  # The tests' precompiled headers: the shared set plus Catch2, built with
  # the tests' definitions (ranav_catch_main's).
  if(TARGET ranav_pch)
    add_library(ranav_test_pch OBJECT ${CMAKE_BINARY_DIR}/ranav_pch.cpp)
    target_link_libraries(ranav_test_pch PRIVATE ranav_catch_main Eigen3::Eigen nlohmann_json::nlohmann_json)
    target_precompile_headers(ranav_test_pch PRIVATE ${RANAV_PCH_HEADERS} <catch2/catch.hpp>)
  endif()

  # NO_PCH: a test whose flags differ (torch's) and whose includes must come
  # in an order of its own.
  function(ranav_tests name dir)
    cmake_parse_arguments(T "NO_PCH" "" "DEPS" ${ARGN})
    ranav_glob_own(srcs ${dir} RANAV_TEST_DIRS)
    if(srcs)
      add_executable(test_${name} ${srcs})
      target_link_libraries(test_${name} PRIVATE ranav_catch_main ${T_DEPS})
      if(TARGET ranav_test_pch AND NOT T_NO_PCH)
        target_precompile_headers(test_${name} REUSE_FROM ranav_test_pch)
      endif()
      # --warn NoTests: a registered name that selects no test case fails
      # instead of passing with "No tests ran" (a name the discovery cannot
      # quote, such as one with an unmatched bracket, would hide its cases).
      catch_discover_tests(test_${name} TEST_PREFIX "${name}: " EXTRA_ARGS --warn NoTests
        WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} PROPERTIES TIMEOUT 600)
    endif()
  endfunction()

  ranav_tests(common      tests/common      DEPS ranav_common)
  ranav_tests(scenario    tests/scenario    DEPS ranav_scenario)
  # The schema cross-check runs Debian's python3 and python3-jsonschema
  # (/usr/bin first: a python3 of pyenv or a venv may have another jsonschema).
  find_program(RANAV_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(RANAV_PYTHON3 python3)
  target_compile_definitions(test_scenario PRIVATE RANAV_PYTHON3="${RANAV_PYTHON3}")
  ranav_tests(world       tests/world       DEPS ranav_world)
  ranav_tests(sensing     tests/sensing     DEPS ranav_sensing)
  ranav_tests(risk        tests/risk        DEPS ranav_risk)
  ranav_tests(perception  tests/perception  DEPS ranav_perception ranav_sim)
  ranav_tests(trajectory  tests/trajectory  DEPS ranav_trajectory)
  ranav_tests(control     tests/control     DEPS ranav_control)
  ranav_tests(metrics     tests/metrics     DEPS ranav_metrics)
  ranav_tests(planning    tests/planning    DEPS ranav_planning)
  ranav_tests(pathbench   tests/pathbench   DEPS ranav_pathbench)
  ranav_tests(search      tests/search      DEPS ranav_search)
  ranav_tests(grid_planner tests/baselines/grid_planner DEPS ranav_grid_planner ranav_sim)
  ranav_tests(astar       tests/baselines/astar DEPS ranav_astar ranav_sim)
  ranav_tests(dstar       tests/baselines/dstar DEPS ranav_dstar ranav_sim)
  ranav_tests(straight    tests/baselines/straight DEPS ranav_straight ranav_sim)
  ranav_tests(ego         tests/baselines/ego DEPS ranav_ego ranav_sim)
  ranav_tests(sim         tests/sim         DEPS ranav_sim)
  ranav_tests(render      tests/render      DEPS ranav_render)
  ranav_tests(suite       tests/suite       DEPS ranav_suite ranav_sim)
  ranav_tests(completion_data tests/completion/data DEPS ranav_completion_data ranav_sim)
  ranav_tests(completion  tests/completion  NO_PCH DEPS ranav_completion ranav_sim torch)
  ranav_tests(app         tests/app         DEPS ranav_app ranav_render)
  ranav_tests(plugin      tests/plugin      DEPS ranav_plugin ranav_sim)
  # Plugins and planner programs that misbehave on purpose, for tests/plugin.
  foreach(bad wrong_abi_plugin no_entry_plugin crash_plugin)
    add_library(${bad} MODULE tests/data/plugin/${bad}.c)
    target_link_libraries(${bad} PRIVATE ranav::planner)
    set_target_properties(${bad} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
  endforeach()
  add_executable(exec_test_child tests/data/plugin/exec_test_child.cpp)
  target_link_libraries(exec_test_child PRIVATE nlohmann_json::nlohmann_json)
  set_target_properties(exec_test_child PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
  if(TARGET test_plugin)
    add_dependencies(test_plugin ranav straight_plugin wrong_abi_plugin no_entry_plugin crash_plugin exec_test_child)
    target_compile_definitions(test_plugin PRIVATE RANAV_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
  endif()
  # The layering (tests/layering/check_layering.py): every #include follows
  # the modules' DEPS and no folder cycle (`layering: modules`); nothing on the
  # planner side reaches src/world/, the ground truth (`layering: ground
  # truth`); and both checks catch a violation of each kind (`layering:
  # self-test`).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  foreach(check modules ground-truth)
    string(REPLACE "-" " " check_name ${check})
    add_test(NAME "layering: ${check_name}"
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/layering/check_layering.py ${CMAKE_SOURCE_DIR} ${check})
  endforeach()
  add_test(NAME "layering: self-test"
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/layering/check_layering.py --self-test)
  # The CI regression: the committed success counts of a reduced batch must
  # not change; `build/ranav regress --bless` re-blesses them.
  add_test(NAME regression_success_counts
    COMMAND ranav regress --baseline ${CMAKE_SOURCE_DIR}/results/baseline.json
            --out ${CMAKE_BINARY_DIR}/regress --jobs 2
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(regression_success_counts PROPERTIES TIMEOUT 900)
  # The tests that run build/ranav (only app's) need it built first.
  add_dependencies(test_app ranav)
endif()

# ---- micro-benchmarks (Google Benchmark, optional) -----------------------------
file(GLOB RANAV_BENCH_SRCS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/bench/*.cpp)
if(benchmark_FOUND AND RANAV_BENCH_SRCS)
  # Not part of `all`: build with `cmake --build build --target ranav_microbench`.
  add_executable(ranav_microbench EXCLUDE_FROM_ALL ${RANAV_BENCH_SRCS})
  target_link_libraries(ranav_microbench PRIVATE ranav_sim benchmark::benchmark benchmark::benchmark_main)
  # The exec protocol's round trips need its test child (tests/data/plugin).
  target_compile_definitions(ranav_microbench PRIVATE RANAV_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
  if(TARGET exec_test_child)
    add_dependencies(ranav_microbench exec_test_child)
  endif()
endif()

if(RANAV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
