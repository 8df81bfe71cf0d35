add_executable(bench_creep_step bench_creep_step.c)
target_link_libraries(bench_creep_step PRIVATE vtgear ${MATH_LIBRARY})
