# The vtgear command. It uses only the public API of the shared library
# (and the library's libc-only atomic file writer, compiled into it).
# Each subcommand lives in cmd_<name>.c and is listed once in commands.def.
# vtgear_apputil: what the command and vtgear-sweep (sweep/) share: option helpers, JSON, the run case folder.
# src/core/atomic_file.c (plain C and POSIX) is compiled in too: the programs write their files as the library does;
# so is src/core/stats.c (libc only): the column statistics of the gear rig are the library's.
add_library(vtgear_apputil STATIC cli.c json.c json_read.c rows.c run_case.c provenance.c run_output.c progress.c
  ${PROJECT_SOURCE_DIR}/src/core/atomic_file.c ${PROJECT_SOURCE_DIR}/src/core/stats.c)
target_include_directories(vtgear_apputil PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vtgear_apputil PUBLIC vtgear)
file(GLOB VTG_CMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.c)
add_executable(vtgear_cli main.c stdout_guard.c ${VTG_CMD_SOURCES})
set_target_properties(vtgear_cli PROPERTIES OUTPUT_NAME vtgear
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(vtgear_cli PRIVATE vtgear_apputil vtgear ${MATH_LIBRARY})
install(TARGETS vtgear_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_subdirectory(sweep)
