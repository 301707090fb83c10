# One test binary per analysis folder, mirroring analysis/. Test names carry the prefix
# "analysis." so that `ctest -R analysis` selects them.
foreach(area fit jamming critical envelope export statistics)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  add_executable(test_analysis_${area} ${sources})
  target_link_libraries(test_analysis_${area} PRIVATE jam::analysis GTest::gtest_main)
  target_include_directories(test_analysis_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(test_analysis_${area} TEST_PREFIX "analysis." DISCOVERY_TIMEOUT 60)
endforeach()

# The report from a store made by the test (the tiny campaign, run without MPI).
file(GLOB report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
add_executable(test_analysis_report ${report_sources})
target_link_libraries(test_analysis_report PRIVATE jam::analysis_report GTest::gtest_main)
target_compile_definitions(test_analysis_report PRIVATE
  JAM_TINY_CAMPAIGN="${PROJECT_SOURCE_DIR}/tests/campaign/campaigns/tiny.json")
gtest_discover_tests(test_analysis_report TEST_PREFIX "analysis." DISCOVERY_TIMEOUT 60)

# The comparison of stores: hand-made analyses and two tiny stores made by the test.
file(GLOB compare_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compare/*.cpp)
add_executable(test_analysis_compare ${compare_sources})
target_link_libraries(test_analysis_compare PRIVATE jam::analysis_compare GTest::gtest_main)
# The tiny store of the report tests.
target_include_directories(test_analysis_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/report)
target_compile_definitions(test_analysis_compare PRIVATE
  JAM_TINY_CAMPAIGN="${PROJECT_SOURCE_DIR}/tests/campaign/campaigns/tiny.json")
gtest_discover_tests(test_analysis_compare TEST_PREFIX "analysis." DISCOVERY_TIMEOUT 60)

# jamanalyze end to end: exports, figure formats, the manifest's clean-up; --version and --help
# of every binary.
add_test(NAME analysis.jamanalyze_exports_and_cleans
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/jamanalyze_test.sh $<TARGET_FILE:jamcampaign>
                 $<TARGET_FILE:jamanalyze> ${PROJECT_SOURCE_DIR}/tests/campaign/campaigns/tiny.json)
set_tests_properties(analysis.jamanalyze_exports_and_cleans PROPERTIES TIMEOUT 240)
