list(APPEND VTG_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/solver_params.c
  ${CMAKE_CURRENT_LIST_DIR}/builder.c
  ${CMAKE_CURRENT_LIST_DIR}/elements.c
  ${CMAKE_CURRENT_LIST_DIR}/system.c
  ${CMAKE_CURRENT_LIST_DIR}/integrator.c
  ${CMAKE_CURRENT_LIST_DIR}/velocity_implicit.c
  ${CMAKE_CURRENT_LIST_DIR}/profile.c
  ${CMAKE_CURRENT_LIST_DIR}/newmark_matrix.c
  ${CMAKE_CURRENT_LIST_DIR}/anderson.c
  ${CMAKE_CURRENT_LIST_DIR}/output.c)
list(APPEND VTG_SOURCES ${CMAKE_CURRENT_LIST_DIR}/output_write.c ${CMAKE_CURRENT_LIST_DIR}/provenance.c
  ${CMAKE_CURRENT_LIST_DIR}/output_hdf5.c)
