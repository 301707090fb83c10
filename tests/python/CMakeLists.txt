# jamstore, the Python reader of the store (python/), with the system Python: a store of the tiny
# campaign read through it.
add_test(NAME python.jamstore_reads_the_store
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/jamstore_test.sh $<TARGET_FILE:jamcampaign>
                 $<TARGET_FILE:jamanalyze> ${PROJECT_SOURCE_DIR}/tests/campaign/campaigns/tiny.json
                 ${PROJECT_SOURCE_DIR}/python)
set_tests_properties(python.jamstore_reads_the_store PROPERTIES TIMEOUT 240)
