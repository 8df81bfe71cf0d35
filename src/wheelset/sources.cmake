list(APPEND VTG_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/wheelset_params.c
  ${CMAKE_CURRENT_LIST_DIR}/fe.c
  ${CMAKE_CURRENT_LIST_DIR}/web.c
  ${CMAKE_CURRENT_LIST_DIR}/wheelset_object.c
  ${CMAKE_CURRENT_LIST_DIR}/wheelset.c
  ${CMAKE_CURRENT_LIST_DIR}/modes_io.c
  ${CMAKE_CURRENT_LIST_DIR}/wheelset_system.c)
