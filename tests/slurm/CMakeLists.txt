# The batch script run for real on a private one-node Slurm on localhost; skipped (77) when
# slurm-wlm and munge are not installed or the cluster cannot start.
if(TARGET jamcampaign)
  add_test(NAME slurm_localhost
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_localhost_test.sh $<TARGET_FILE:jamcampaign>
                   ${PROJECT_SOURCE_DIR}/tests/campaign/campaigns/tiny-long.json)
  set_tests_properties(slurm_localhost PROPERTIES SKIP_RETURN_CODE 77 LABELS slurm TIMEOUT 300)
endif()
