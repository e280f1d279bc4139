cmake_minimum_required(VERSION 3.18)
project(gts VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere: the static layer libraries also go into the Python
# extension module (python/), a shared object. (-fno-semantic-interposition keeps GCC
# inlining as without -fPIC; floating-point results do not depend on it.)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

# Python: Debian's interpreter, whose packages (numpy, pytest, pandas, pybind11) install-deps.sh
# installs, unless one is given (-DPython3_EXECUTABLE=...); a pyenv or venv python3 earlier on
# PATH would lack them.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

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

# --- the layers (DESIGN.md; README "Where the code lives") -----------------------------
# One static library per layer of src/, with an explicit source list. Each target links
# exactly the layers and libraries its files include: PUBLIC when one of its headers does,
# PRIVATE when only its .cpp files do (ctest link_graph checks this against the #includes,
# tests/tree/check_link_graph.py). NLopt, Ipopt and Ceres are private to their adapters,
# except Ceres in identify/, whose headers template on ceres::Jet.
#   gts_layer(<target> SOURCES <.cpp ...> [PUBLIC <dep ...>] [PRIVATE <dep ...>])
# Headers are reached as "sim/simulate.hpp" inside the project and as <gts/sim/simulate.hpp>
# by users: the build tree's include/gts links to src/, the installed tree has include/gts/.
set(GTS_BUILD_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${GTS_BUILD_INCLUDE_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/src ${GTS_BUILD_INCLUDE_DIR}/gts SYMBOLIC)
function(gts_layer target)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${target} STATIC ${L_SOURCES})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
                                              $<BUILD_INTERFACE:${GTS_BUILD_INCLUDE_DIR}>)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
endfunction()

gts_layer(gts_model
  SOURCES src/model/parallel.cpp src/model/plant_params.cpp src/model/process_map.cpp
  PUBLIC Eigen3::Eigen)
gts_layer(gts_control
  SOURCES src/control/controller.cpp src/control/pole_placement.cpp
  PUBLIC gts_model Eigen3::Eigen)
gts_layer(gts_sim
  SOURCES src/sim/reference.cpp src/sim/simulate.cpp
  PUBLIC gts_model gts_control Eigen3::Eigen)
gts_layer(gts_analysis
  SOURCES
    src/analysis/claims_at_rest.cpp src/analysis/claims_deadzone.cpp
    src/analysis/claims_format.cpp src/analysis/claims_linearisation.cpp
    src/analysis/claims_steady_state.cpp src/analysis/claims_theorem4.cpp
    src/analysis/edge_response.cpp src/analysis/equilibrium.cpp
    src/analysis/finite_time_metrics.cpp src/analysis/hunting_check.cpp
    src/analysis/iota_range.cpp src/analysis/l1_norm.cpp src/analysis/linear_response.cpp
    src/analysis/metrics.cpp src/analysis/modelling_error.cpp
    src/analysis/paper_reproduction.cpp src/analysis/rest_stability.cpp
    src/analysis/simulation_run.cpp src/analysis/softening_error_sup.cpp
    src/analysis/theorem4_bounds.cpp src/analysis/theta_search.cpp
    src/analysis/verification_run.cpp src/analysis/verification_scenarios.cpp
  PUBLIC gts_model gts_control gts_sim Eigen3::Eigen)
# model, control, sim and analysis: Eigen only.
add_library(gts_core INTERFACE)
target_link_libraries(gts_core INTERFACE gts_model gts_control gts_sim gts_analysis)

# tune: the NLopt and Ipopt adapters (and Ceres' Jets for exact gradients), all private.
gts_layer(gts_tune
  SOURCES
    src/tune/design_space.cpp src/tune/evaluate.cpp src/tune/identified_scenarios.cpp
    src/tune/ipopt_solver.cpp src/tune/lagrangian_hessian.cpp src/tune/nlopt_solver.cpp
    src/tune/smooth_nlp.cpp src/tune/solver_common.cpp src/tune/solver_pipeline.cpp
    src/tune/tune_outcome.cpp src/tune/tune_problem.cpp src/tune/tuner.cpp
  PUBLIC gts_model gts_control gts_sim gts_analysis Eigen3::Eigen
  PRIVATE NLopt::nlopt PkgConfig::IPOPT Ceres::ceres)
# identify: Ceres (public: its headers template the dynamics on ceres::Jet).
gts_layer(gts_identify
  SOURCES
    src/identify/bootstrap.cpp src/identify/equation_error.cpp src/identify/experiment.cpp
    src/identify/identify.cpp
    src/identify/input_interpolation.cpp src/identify/monte_carlo.cpp
    src/identify/multiple_shooting.cpp src/identify/sampling.cpp src/identify/hold_choice.cpp
    src/identify/model_choice.cpp src/identify/signal_estimates.cpp src/identify/uncertainty.cpp
  PUBLIC gts_model gts_sim Ceres::ceres Eigen3::Eigen)
# The Jet-heavy files of the fit (RK4 on ceres::Jet<double, 12> in every segment residual):
# GCC's default inlining limits leave Eigen's unrolled 12-wide Jet assignments as calls (a
# third of the fit's samples); raised for these two files only, the 20 s paper identify takes
# 0.56 s of CPU instead of 0.92 s with bit-identical estimates (issue 15, goal 4).
# (The templates are instantiated again in every file that uses them and the linker keeps one
# copy: bench_identify.cpp, which instantiates them too, gets the same options below.)
set(GTS_JET_INLINE_OPTIONS "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(GTS_JET_INLINE_OPTIONS
      "--param=max-inline-insns-single=2000;--param=inline-unit-growth=400;--param=large-function-growth=800")
  set_source_files_properties(src/identify/multiple_shooting.cpp src/identify/identify.cpp
    PROPERTIES COMPILE_OPTIONS "${GTS_JET_INLINE_OPTIONS}")
endif()

# --- embedded default problems (problems/*.yaml compiled into the binary) ------------
set(GTS_PROBLEM_FILES
  problems/identify_paper_pd_sine.yaml problems/identify_stiff_gear_pd_fast_sine.yaml
  problems/identify_stiff_gear_pd_sine.yaml problems/paper_fl_printed_step_rho20.yaml
  problems/paper_fl_square_rho2.yaml problems/paper_fl_square_rho20.yaml
  problems/paper_fl_step_rho2.yaml problems/paper_fl_step_rho20.yaml
  problems/paper_pd_observer_square.yaml problems/paper_pd_square.yaml
  problems/paper_pd_step.yaml problems/tune_paper.yaml problems/tune_paper_equilibrium.yaml
  problems/tune_paper_margins.yaml problems/tune_robust.yaml)
list(TRANSFORM GTS_PROBLEM_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
string(REPLACE ";" "|" GTS_PROBLEM_FILES_ARG "${GTS_PROBLEM_FILES}")
set(GTS_EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_problems.cpp)
add_custom_command(
  OUTPUT ${GTS_EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${GTS_EMBED_CPP} "-DFILES=${GTS_PROBLEM_FILES_ARG}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_problems.cmake
  DEPENDS ${GTS_PROBLEM_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_problems.cmake
  COMMENT "Embedding problems/*.yaml"
  VERBATIM)

# io: problem files, CSV, JSON, plots. (Its tuning-problem parser builds tune types and
# its identify-problem parser identify:: ones, so io sits above tune and identify.)
gts_layer(gts_io
  SOURCES
    src/io/batch_manifest.cpp src/io/bound_json.cpp src/io/csv.cpp src/io/csv_write.cpp src/io/design_file.cpp
    src/io/embedded_problems_lookup.cpp src/io/files.cpp src/io/identify_problem.cpp
    src/io/log_columns.cpp src/io/log_csv.cpp src/io/number_format.cpp src/io/output_folder.cpp src/io/plot.cpp
    src/io/problem.cpp src/io/problem_keys.cpp src/io/report.cpp src/io/sensor.cpp
    src/io/synthetic_experiment.cpp src/io/trajectory_io.cpp src/io/tune_problem_file.cpp
    src/io/verify_inputs.cpp src/io/yaml_util.cpp
    ${GTS_EMBED_CPP}
  PUBLIC gts_model gts_sim gts_analysis gts_tune gts_identify yaml-cpp
         nlohmann_json::nlohmann_json)

# report: formats each command's result (one struct per command, computed below it) into
# files and plots; never simulates or calls a solver (ctest link_graph checks its includes).
gts_layer(gts_report
  SOURCES
    src/report/identify_report.cpp src/report/reproduce_report.cpp
    src/report/simulate_report.cpp src/report/tune_report.cpp src/report/verify_report.cpp
    src/report/verify_units.cpp
  PUBLIC gts_analysis gts_identify gts_io gts_tune nlohmann_json::nlohmann_json)

# Every layer, for the tests, benches, fuzz harnesses and examples.
add_library(gts INTERFACE)
target_link_libraries(gts INTERFACE gts_core gts_tune gts_identify gts_io gts_report)
add_library(gts::gts ALIAS gts)

# --- command line -----------------------------------------------------------------------
add_executable(gts_cli
  src/cli/cmd_batch.cpp src/cli/cmd_identify.cpp src/cli/cmd_reproduce.cpp
  src/cli/cmd_simulate.cpp src/cli/cmd_tune.cpp src/cli/cmd_verify.cpp src/cli/interrupt.cpp
  src/cli/job_runner.cpp src/cli/main.cpp src/cli/progress.cpp)
set_target_properties(gts_cli PROPERTIES OUTPUT_NAME gts)
target_compile_definitions(gts_cli PRIVATE GTS_VERSION="${PROJECT_VERSION}")
target_link_libraries(gts_cli PRIVATE gts_model gts_analysis gts_tune gts_identify gts_io
                                      gts_report CLI11::CLI11 nlohmann_json::nlohmann_json)
# MPI ranks for `mpirun -np N gts batch` (Open MPI from Debian, scripts/install-deps.sh);
# without it gts batch runs as one rank (--workers) and says so when started by mpirun.
option(GTS_MPI "MPI ranks for gts batch, when CMake finds MPI" ON)
if(GTS_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # MPI's C API from C++ (no deprecated C++ bindings)
  find_package(MPI COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND)
  target_sources(gts_cli PRIVATE src/cli/batch_ranks_mpi.cpp)
  target_link_libraries(gts_cli PRIVATE MPI::MPI_CXX)
else()
  target_sources(gts_cli PRIVATE src/cli/batch_ranks_serial.cpp)
endif()

include(cmake/gts_install.cmake)

# Python bindings (python/README.md): the module gts, in the build tree and installed
# (added after the tests are enabled, so its pytest suite registers with ctest).
option(GTS_PYTHON "Build the Python module (pybind11)" ON)

if(BUILD_TESTING)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  # (src/cli/interrupt.cpp too: its signal handling is tested in-process, in a child; and
  # src/cli/progress.cpp: its throttling gap.)
  add_executable(gts_tests tests/main.cpp src/cli/interrupt.cpp src/cli/progress.cpp
    tests/test_bad_input_catalogue.cpp tests/test_batch.cpp tests/test_bounds.cpp
    tests/test_cli_output.cpp
    tests/test_cli_simulate.cpp
    tests/test_contact_stability.cpp tests/test_controllers.cpp tests/test_deadzone.cpp
    tests/test_edge_response.cpp tests/test_equilibrium.cpp tests/test_file_formats.cpp tests/test_log_columns.cpp tests/test_identify_logs.cpp tests/test_identify_logs_cli.cpp
    tests/test_finite_time_metrics.cpp tests/test_fl_law.cpp tests/test_hunting_check.cpp
    tests/test_identify_bootstrap.cpp tests/test_identify_cli.cpp tests/test_identify_covariance.cpp
    tests/test_identify_drive_params.cpp
    tests/test_identify_hard_events.cpp tests/test_identify_identifiability.cpp
    tests/test_identify_integrator.cpp tests/test_identify_recovery.cpp
    tests/test_identify_segment_cost.cpp
    tests/test_identify_speeds.cpp tests/test_input_interpolation.cpp tests/test_integrator.cpp tests/test_closed_loop_fast.cpp
    tests/test_l1_norm.cpp tests/test_law_plant.cpp tests/test_local_derivatives.cpp
    tests/test_metrics.cpp
    tests/test_output_folder.cpp tests/test_output_folder_kill.cpp tests/test_parallel.cpp tests/test_process_map.cpp
    tests/test_plant.cpp tests/test_plant_extension.cpp
    tests/test_pole_placement.cpp tests/test_problem_io.cpp tests/test_reference.cpp
    tests/test_reliability.cpp tests/test_rk4_ad.cpp tests/test_rk4_events.cpp
    tests/test_sampled_torque.cpp tests/test_sensor.cpp tests/test_sensor_export.cpp
    tests/test_identify_detection.cpp tests/test_stiff_switching.cpp
    tests/test_torque_peak.cpp
    tests/test_tune_band_margin.cpp
    tests/test_tune_cli.cpp tests/test_tune_design.cpp tests/test_tune_gradient.cpp
    tests/test_tune_hessian.cpp tests/test_tune_pareto.cpp tests/test_tune_rest.cpp
    tests/test_tune_smooth_local.cpp tests/test_tune_solvers.cpp tests/test_tune_starts.cpp
    tests/test_tune_trust_region.cpp tests/test_verify_cli.cpp tests/test_verify_scenarios.cpp
    tests/test_verify_sigma.cpp)
  target_link_libraries(gts_tests PRIVATE gts::gts Catch2::Catch2 Ceres::ceres)
  target_compile_definitions(gts_tests PRIVATE
    GTS_CLI="$<TARGET_FILE:gts_cli>" GTS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    GTS_VERSION="${PROJECT_VERSION}")
  add_dependencies(gts_tests gts_cli)
  include(Catch)
  catch_discover_tests(gts_tests)
  # The README's worked example, end to end through the binary (small budgets).
  add_test(NAME workflow_log_identify_tune_verify
           COMMAND ${CMAKE_COMMAND} -E env GTS=$<TARGET_FILE:gts_cli> QUICK=1
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/workflow/run.sh ${CMAKE_CURRENT_BINARY_DIR}/workflow_example)
  # gts batch on a fleet of eight worn axes: serial against --workers 2, and under
  # `mpirun -np 2` when the build has MPI (tests/batch/fleet.sh).
  if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    add_test(NAME batch_fleet_mpi
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/batch/fleet.sh $<TARGET_FILE:gts_cli>
                     ${CMAKE_CURRENT_BINARY_DIR}/batch_fleet_mpi 1)
  else()
    add_test(NAME batch_fleet
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/batch/fleet.sh $<TARGET_FILE:gts_cli>
                     ${CMAKE_CURRENT_BINARY_DIR}/batch_fleet 0)
  endif()
  # The README's tutorial (a drive's export in ms, A and counts → log.csv → gts identify),
  # checked against the stand-in drive's truth.
  add_test(NAME tutorial_own_drive_log
           COMMAND ${CMAKE_COMMAND} -E env GTS=$<TARGET_FILE:gts_cli> PLOTS=0
                   bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/own_drive/run.sh ${CMAKE_CURRENT_BINARY_DIR}/own_drive_example)
  # The tree itself: results/ as committed (size, ignore rules, README links) and the link
  # graph against the #includes (tests/tree).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME results_tree
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tests/tree/check_results_tree.py
                   ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(results_tree PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME link_graph
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/tests/tree/check_link_graph.py
                   ${CMAKE_CURRENT_SOURCE_DIR})
  # The installed package: a downstream CMake project and the Python module from the prefix.
  if(GTS_PYTHON)
    add_test(NAME install_package
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check_install.sh
                     ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                     ${Python3_EXECUTABLE})
  endif()
  # Parser fuzz harnesses (tests/fuzz): ctests fuzz_replay_* replay their seed corpora.
  add_subdirectory(tests/fuzz)
endif()

if(GTS_PYTHON)
  add_subdirectory(python)
endif()

if(BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  foreach(name bench_identify bench_parallel bench_simulate bench_tune)
    add_executable(${name} benches/${name}.cpp)
    target_link_libraries(${name} PRIVATE gts::gts benchmark::benchmark)
    target_include_directories(${name} PRIVATE tests)  # tests/support: shared experiments
  endforeach()
  set_source_files_properties(benches/bench_identify.cpp
    PROPERTIES COMPILE_OPTIONS "${GTS_JET_INLINE_OPTIONS}")
  # BM_IdentifyRealistic reads results/identification/realistic/ from the source tree.
  target_compile_definitions(bench_identify PRIVATE GTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
