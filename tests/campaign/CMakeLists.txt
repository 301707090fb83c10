file(GLOB job_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/job/*.cpp)
add_executable(test_campaign_job ${job_tests})
target_link_libraries(test_campaign_job PRIVATE jam::job GTest::gtest_main)
gtest_discover_tests(test_campaign_job DISCOVERY_TIMEOUT 60)

# jamjob refuses bad input before writing anything, and fails a job with non-finite numbers.
add_test(NAME campaign.jamjob_refuses_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/job/jamjob_test.sh $<TARGET_FILE:jamjob>)
set_tests_properties(campaign.jamjob_refuses_bad_input PROPERTIES TIMEOUT 120)

# jamjob starts from packings made elsewhere, prints progress, checkpoints at SIGTERM.
add_test(NAME campaign.jamjob_starts_reports_and_stops
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/job/jamjob_start_test.sh $<TARGET_FILE:jamjob>)
set_tests_properties(campaign.jamjob_starts_reports_and_stops PROPERTIES TIMEOUT 180)

foreach(area plan store run)
  file(GLOB area_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cpp)
  add_executable(test_campaign_${area} ${area_tests})
  target_link_libraries(test_campaign_${area} PRIVATE jam::campaign GTest::gtest_main)
  target_compile_definitions(test_campaign_${area} PRIVATE
    JAM_TINY_CAMPAIGN="${CMAKE_CURRENT_SOURCE_DIR}/campaigns/tiny.json"
    JAM_SHIPPED_CAMPAIGNS="${PROJECT_SOURCE_DIR}/campaigns")
  gtest_discover_tests(test_campaign_${area} DISCOVERY_TIMEOUT 60)
endforeach()

add_executable(store_digest support/store_digest.cpp)
target_link_libraries(store_digest PRIVATE jam::campaign)

# The campaign engine's shell tests: run/SCRIPT BIN_FOLDER campaigns/CAMPAIGN, under mpirun.
function(campaign_run_test name script campaign timeout)
  add_test(NAME campaign.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/${script} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                   ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/${campaign})
  set_tests_properties(campaign.${name} PROPERTIES TIMEOUT ${timeout} LABELS mpi)
endfunction()

# Two ranks under mpirun: ranks do not change the numbers, SIGKILL and SIGUSR1 resume bit for
# bit, a foreign store is refused, a damaged one rebuilt.
campaign_run_test(resume_kill_and_ranks resume_test.sh tiny.json 240)
# The failure path: a blow-up is recorded with its reason, its dependants fail, the rest runs.
campaign_run_test(failed_jobs_are_recorded failure_test.sh failing.json 120)
# What is not a store of this campaign is refused (status 2), untouched, nothing written beside it.
campaign_run_test(foreign_paths_are_refused refusal_test.sh tiny.json 240)
# The lock is on the resolved store path: a symbolic link or ".." cannot make two masters.
campaign_run_test(lock_holds_for_every_spelling lock_test.sh tiny.json 120)
# Damaged checkpoints and results are set aside and their jobs run again: the same numbers.
campaign_run_test(damaged_job_files_heal heal_test.sh tiny.json 180)
# Exit statuses: usage errors 2 in every binary, SIGINT/SIGTERM 3 (one rank, jamcampaign-mpirun),
# another campaign's store refused with 2 and no MPI_Abort.
campaign_run_test(exit_statuses exit_status_test.sh tiny.json 300)
# Watching a run: jamcampaign --status on a running, a stopped and a complete campaign.
campaign_run_test(status_of_a_running_campaign status_test.sh tiny-long.json 240)
