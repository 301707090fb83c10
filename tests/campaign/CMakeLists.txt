file(GLOB job_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/job/*.cpp)
add_executable(test_campaign_job ${job_tests})
target_link_libraries(test_campaign_job PRIVATE jam::job GTest::gtest_main)
gtest_discover_tests(test_campaign_job DISCOVERY_TIMEOUT 60)
