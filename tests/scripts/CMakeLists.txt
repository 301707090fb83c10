# scripts/: the force-chain picture drawn from a tiny campaign's exports (skipped without pvpython
# or Xvfb).
add_test(NAME scripts.force_chains_draws_the_picture
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/force_chains_test.sh $<TARGET_FILE:jamcampaign>
                 $<TARGET_FILE:jamanalyze> ${PROJECT_SOURCE_DIR}/tests/campaign/campaigns/tiny.json
                 ${PROJECT_SOURCE_DIR}/scripts/force-chains)
set_tests_properties(scripts.force_chains_draws_the_picture PROPERTIES TIMEOUT 240
                     SKIP_RETURN_CODE 77)
