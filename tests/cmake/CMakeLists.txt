# cmake --install and find_package(jamcampaign) from a site's module.
add_test(NAME cmake.install_and_consume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cmake.install_and_consume PROPERTIES TIMEOUT 300)
