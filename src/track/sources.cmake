list(APPEND VTG_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/track_params.c
  ${CMAKE_CURRENT_LIST_DIR}/rail.c
  ${CMAKE_CURRENT_LIST_DIR}/slab.c
  ${CMAKE_CURRENT_LIST_DIR}/slab_coupling.c
  ${CMAKE_CURRENT_LIST_DIR}/track.c
  ${CMAKE_CURRENT_LIST_DIR}/track_create.c
  ${CMAKE_CURRENT_LIST_DIR}/point_sums.c
  ${CMAKE_CURRENT_LIST_DIR}/window.c
  ${CMAKE_CURRENT_LIST_DIR}/receptance.c
  ${CMAKE_CURRENT_LIST_DIR}/irregularity.c
  ${CMAKE_CURRENT_LIST_DIR}/roughness.c
  ${CMAKE_CURRENT_LIST_DIR}/track_system.c)
