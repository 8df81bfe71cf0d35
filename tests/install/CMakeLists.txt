# Install test: staging prefix, consumers via find_package and pkg-config (docs/developing.md, "Tests").
add_test(NAME install_consumers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work ${VTG_PYTHON})
set_tests_properties(install_consumers PROPERTIES LABELS install)
# examples/custom_vehicle built against a staged installation and run against its answer files.
add_test(NAME install_custom_vehicle
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/custom_vehicle_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/custom_vehicle ${VTG_PYTHON})
set_tests_properties(install_custom_vehicle PROPERTIES LABELS "install;example")
