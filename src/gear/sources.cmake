list(APPEND VTG_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/gear_params.c
  ${CMAKE_CURRENT_LIST_DIR}/gear_geometry.c
  ${CMAKE_CURRENT_LIST_DIR}/gear_stiffness.c
  ${CMAKE_CURRENT_LIST_DIR}/gear_pair.c
  ${CMAKE_CURRENT_LIST_DIR}/gear_mesh.c
  ${CMAKE_CURRENT_LIST_DIR}/gear_rig.c
  ${CMAKE_CURRENT_LIST_DIR}/gear_drive.c
  ${CMAKE_CURRENT_LIST_DIR}/gear_chain.c)
