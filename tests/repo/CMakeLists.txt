# The repository stands alone: no tracked file reads or cites material outside it (docs/developing.md,
# "A clone with nothing beside it"); the README's C and Python snippets run as written.
add_test(NAME standalone_guard
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/standalone_guard.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(standalone_guard PROPERTIES LABELS repo)
add_test(NAME readme_snippets
  COMMAND ${VTG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/readme_snippets.py ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/readme $<TARGET_FILE:vtgear>)
set_tests_properties(readme_snippets PROPERTIES LABELS "repo;install;python")
# docs/validation.md's tables name their checks by test source and line: each reference must hold a check
# whose message matches the row (tests/repo/validation_refs.py)
add_test(NAME validation_refs COMMAND ${VTG_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validation_refs.py ${PROJECT_SOURCE_DIR})
set_tests_properties(validation_refs PROPERTIES LABELS repo)
