cmake_minimum_required(VERSION 3.18)
project(gts VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BUILD_TESTING "Build the Catch2 tests" ON)
option(BUILD_BENCHMARKS "Build the Google Benchmark benches" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_compile_options(-Wall -Wextra)

# --- sanitizer and fuzzing builds (issue 11; tests/fuzz/README.md) ------------------------
# GTS_SANITIZE (make sanitize): ASan + UBSan on every target, any UB report fatal.
option(GTS_SANITIZE "Build every target with AddressSanitizer and UBSan" OFF)
if(GTS_SANITIZE)
  set(GTS_SANITIZE_FLAGS
      -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${GTS_SANITIZE_FLAGS})
  add_link_options(${GTS_SANITIZE_FLAGS})
endif()
# GTS_FUZZ (make fuzz, Clang): every target gets libFuzzer's coverage instrumentation with
# ASan + UBSan, and tests/fuzz links its harnesses as libFuzzer binaries.
option(GTS_FUZZ "Build the parser fuzz harnesses as libFuzzer binaries (Clang only)" OFF)
if(GTS_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- core library: model, control, sim, analysis (no solver libraries) -------------
file(GLOB GTS_CORE_SOURCES CONFIGURE_DEPENDS
  src/model/*.cpp src/control/*.cpp src/sim/*.cpp src/analysis/*.cpp)
add_library(gts_core STATIC ${GTS_CORE_SOURCES})
target_include_directories(gts_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gts_core PUBLIC Eigen3::Eigen)

# --- embedded default problems (problems/*.yaml compiled into the binary) ------------
file(GLOB GTS_PROBLEM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/problems/*.yaml)
set(GTS_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_problems.cpp)
add_custom_command(
  OUTPUT ${GTS_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${GTS_EMBED_CPP} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/problems
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_problems.cmake
  DEPENDS ${GTS_PROBLEM_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_problems.cmake
  COMMENT "Embedding problems/*.yaml")

# --- io: problem files, CSV, JSON, plots ------------------------------------------------
file(GLOB GTS_IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
add_library(gts_io STATIC ${GTS_IO_SOURCES} ${GTS_EMBED_CPP})
target_link_libraries(gts_io PUBLIC gts_core yaml-cpp nlohmann_json::nlohmann_json)

# --- tune (NLopt, Ipopt adapters) and identify (Ceres) layers ----------------------
# Solver libraries are linked only here; model/control/sim/analysis never see them.
file(GLOB GTS_TUNE_SOURCES CONFIGURE_DEPENDS src/tune/*.cpp)
file(GLOB GTS_IDENTIFY_SOURCES CONFIGURE_DEPENDS src/identify/*.cpp)
set(GTS_LAYERS gts_core gts_io)
if(GTS_TUNE_SOURCES)
  add_library(gts_tune STATIC ${GTS_TUNE_SOURCES})
  target_link_libraries(gts_tune PUBLIC gts_core gts_io NLopt::nlopt PkgConfig::IPOPT Ceres::ceres)
  list(APPEND GTS_LAYERS gts_tune)
  # The tuning-problem parser (io/tune_problem_file.cpp) builds tune:: types and draws robust
  # scenarios from an identification (tune/identified_scenarios.hpp): io needs tune at link
  # time, a static-library cycle CMake resolves by repeating both (issue 12 untangles it).
  target_link_libraries(gts_io PUBLIC gts_tune)
endif()
if(GTS_IDENTIFY_SOURCES)
  add_library(gts_identify STATIC ${GTS_IDENTIFY_SOURCES})
  target_link_libraries(gts_identify PUBLIC gts_core gts_io Ceres::ceres)
  list(APPEND GTS_LAYERS gts_identify)
endif()

add_library(gts INTERFACE)
target_link_libraries(gts INTERFACE ${GTS_LAYERS})
add_library(gts::gts ALIAS gts)

# --- command line -----------------------------------------------------------------------
file(GLOB GTS_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(gts_cli ${GTS_CLI_SOURCES})
set_target_properties(gts_cli PROPERTIES OUTPUT_NAME gts)
target_link_libraries(gts_cli PRIVATE gts::gts CLI11::CLI11)

if(BUILD_TESTING)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  file(GLOB GTS_TEST_SOURCES CONFIGURE_DEPENDS tests/test_*.cpp)
  add_executable(gts_tests tests/main.cpp ${GTS_TEST_SOURCES})
  target_link_libraries(gts_tests PRIVATE gts::gts Catch2::Catch2 Ceres::ceres)
  target_compile_definitions(gts_tests PRIVATE
    GTS_CLI="$<TARGET_FILE:gts_cli>" GTS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(gts_tests gts_cli)
  include(Catch)
  catch_discover_tests(gts_tests)
  # The README's worked example, end to end through the binary (small budgets).
  add_test(NAME workflow_log_identify_tune_verify
           COMMAND ${CMAKE_COMMAND} -E env GTS=$<TARGET_FILE:gts_cli> QUICK=1
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/workflow/run.sh ${CMAKE_CURRENT_BINARY_DIR}/workflow_example)
  # Parser fuzz harnesses (tests/fuzz): ctests fuzz_replay_* replay their seed corpora.
  add_subdirectory(tests/fuzz)
endif()

if(BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB GTS_BENCH_SOURCES CONFIGURE_DEPENDS benches/bench_*.cpp)
  foreach(src ${GTS_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE gts::gts benchmark::benchmark)
  endforeach()
endif()
