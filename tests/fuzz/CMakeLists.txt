# libFuzzer harnesses (option VTG_FUZZ, clang only; docs/reliability.md). scripts/test.sh builds them in
# build-fuzz/ with -fsanitize=fuzzer,address,undefined and runs each on its corpus for a few seconds.
# Each harness links the static archive of the library (instrumented like the harness) and, for the command
# line, the sources of apps/ without their main.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VTG_FUZZ needs clang (libFuzzer): configure with CC=clang")
endif()
set(VTG_FUZZ_HARNESSES casefile profile irregularity modes cli)
file(GLOB VTG_FUZZ_CLI_SOURCES ${PROJECT_SOURCE_DIR}/apps/cmd_*.c)
foreach(h IN LISTS VTG_FUZZ_HARNESSES)
  set(src fuzz_${h}.c)
  if(h STREQUAL "cli")
    list(APPEND src ${PROJECT_SOURCE_DIR}/apps/main.c ${PROJECT_SOURCE_DIR}/apps/cli.c ${PROJECT_SOURCE_DIR}/apps/json.c
         ${PROJECT_SOURCE_DIR}/apps/json_read.c ${PROJECT_SOURCE_DIR}/apps/rows.c ${PROJECT_SOURCE_DIR}/apps/run_case.c
         ${PROJECT_SOURCE_DIR}/apps/provenance.c ${PROJECT_SOURCE_DIR}/apps/run_output.c ${PROJECT_SOURCE_DIR}/apps/progress.c
         ${VTG_FUZZ_CLI_SOURCES})
  endif()
  add_executable(fuzz_${h} ${src})
  target_include_directories(fuzz_${h} PRIVATE ${PROJECT_SOURCE_DIR}/apps)
  target_compile_definitions(fuzz_${h} PRIVATE VTG_CLI_NO_MAIN)
  target_link_libraries(fuzz_${h} PRIVATE vtgear_testing ${MATH_LIBRARY})
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
endforeach()
