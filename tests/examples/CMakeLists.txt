# The example programs (examples/*) run against answer files (tests/examples/answers/<target>.txt, the expected
# output with its tolerance line; compare_answer.py). The tolerances are those of the printed digits: the
# programs print 3 to 6 significant digits, and an answer changes only when the physics or a default does. The
# custom-vehicle examples are also built and run against a staged installation (tests/install).
set(VTG_EXAMPLE_ANSWERS ${CMAKE_CURRENT_SOURCE_DIR}/answers)
# vtg_add_example_test(<target> [args...])
function(vtg_add_example_test target)
  if(NOT TARGET ${target})
    return()
  endif()
  add_test(NAME ${target}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_example.sh ${VTG_PYTHON} $<TARGET_FILE:${target}>
            ${VTG_EXAMPLE_ANSWERS}/${target}.txt ${CMAKE_CURRENT_BINARY_DIR}/${target} ${ARGN})
  set_tests_properties(${target} PROPERTIES LABELS example ENVIRONMENT "VTG_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

vtg_add_example_test(example_conicity_map)
vtg_add_example_test(example_gear_rig)
vtg_add_example_test(example_transmission_chain)
vtg_add_example_test(example_quarter_car)
vtg_add_example_test(example_wheel_on_track)
vtg_add_example_test(example_acceleration_run)
vtg_add_example_test(example_running_350 vehicle.run.duration=0.5)
vtg_add_example_test(example_wheelset_roller_rig)
vtg_add_example_test(example_quarter_car_slab)
vtg_add_example_test(example_powered_bogie)
