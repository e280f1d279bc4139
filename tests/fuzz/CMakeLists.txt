# Parser fuzz harnesses (issue 11; tests/fuzz/README.md). With Clang and GTS_FUZZ=ON each
# harness is a libFuzzer binary (ASan + UBSan; the libraries are instrumented by the top-level
# GTS_FUZZ block); otherwise each is linked with replay_main.cpp. Either way the ctest
# fuzz_replay_<name> runs the committed seed corpus corpus/<name>/ through the harness.
set(GTS_FUZZ_NAMES problem tune_problem identify_problem log)

option(GTS_FUZZ_TOLERATE_YAML_EXCEPTIONS
       "Harnesses treat YAML::Exception as a known finding (printed once) instead of aborting" OFF)

set(GTS_FUZZ_LIBFUZZER OFF)
if(GTS_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(GTS_FUZZ_LIBFUZZER ON)
  else()
    message(WARNING "GTS_FUZZ needs Clang (libFuzzer); building the replay harnesses instead")
  endif()
endif()

set(GTS_FUZZ_TARGETS)
foreach(name ${GTS_FUZZ_NAMES})
  set(target fuzz_${name})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE gts::gts)
  if(GTS_FUZZ_TOLERATE_YAML_EXCEPTIONS)
    target_compile_definitions(${target} PRIVATE GTS_FUZZ_TOLERATE_YAML_EXCEPTIONS)
  endif()
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(GTS_FUZZ_LIBFUZZER)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    # -runs=0: execute the corpus once, no fuzzing (libFuzzer never writes into it then).
    add_test(NAME fuzz_replay_${name} COMMAND ${target} -runs=0 ${corpus})
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    add_test(NAME fuzz_replay_${name} COMMAND ${target} ${corpus})
  endif()
  # Reproducers of open findings: fail until the bug in src/ is fixed (ctest -LE fuzz_findings
  # skips them); once fixed, move the files into corpus/<name>/.
  file(GLOB findings CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/findings/${name}/*)
  if(findings)
    add_test(NAME fuzz_findings_${name} COMMAND ${target} ${findings})
    set_tests_properties(fuzz_findings_${name} PROPERTIES LABELS fuzz_findings)
  endif()
  list(APPEND GTS_FUZZ_TARGETS ${target})
endforeach()

# `cmake --build <dir> --target fuzz_harnesses`: the harnesses only (make fuzz).
add_custom_target(fuzz_harnesses DEPENDS ${GTS_FUZZ_TARGETS})
