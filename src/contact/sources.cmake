list(APPEND VTG_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/contact_params.c
  ${CMAKE_CURRENT_LIST_DIR}/hertz.c
  ${CMAKE_CURRENT_LIST_DIR}/creep.c
  ${CMAKE_CURRENT_LIST_DIR}/creep_implicit.c
  ${CMAKE_CURRENT_LIST_DIR}/profile.c
  ${CMAKE_CURRENT_LIST_DIR}/profile_data.c
  ${CMAKE_CURRENT_LIST_DIR}/geometry.c
  ${CMAKE_CURRENT_LIST_DIR}/wheel_rail.c
  ${CMAKE_CURRENT_LIST_DIR}/coupling.c
  ${CMAKE_CURRENT_LIST_DIR}/coupling_ws.c
  ${CMAKE_CURRENT_LIST_DIR}/coupling_eval.c
  ${CMAKE_CURRENT_LIST_DIR}/coupling_implicit.c
  ${CMAKE_CURRENT_LIST_DIR}/coupling_slab.c
  ${CMAKE_CURRENT_LIST_DIR}/coupling_flex.c
  ${CMAKE_CURRENT_LIST_DIR}/coupling_statics.c
  ${CMAKE_CURRENT_LIST_DIR}/creep_step.c)

# Where the benchmark profiles are found (src/contact/profile_data.c): share/vtgear relative to the installed
# library's directory, and the source tree's data/ for a library run from its build tree.
file(RELATIVE_PATH VTG_LIB_TO_DATA "${CMAKE_INSTALL_FULL_LIBDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/vtgear")
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/profile_data.c PROPERTIES COMPILE_DEFINITIONS
  "VTG_LIB_TO_DATA=\"${VTG_LIB_TO_DATA}\";VTG_SOURCE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/data\"")
