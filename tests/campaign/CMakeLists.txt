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

# Two ranks under mpirun: ranks do not change the numbers, SIGKILL and SIGUSR1 resume bit for
# bit, a foreign store is refused, a damaged one rebuilt.
add_test(NAME campaign.resume_kill_and_ranks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/resume_test.sh $<TARGET_FILE:jamcampaign>
                 $<TARGET_FILE:store_digest> ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/tiny.json)
set_tests_properties(campaign.resume_kill_and_ranks PROPERTIES TIMEOUT 240 LABELS mpi)

# The failure path: a blow-up is recorded with its reason, its dependants fail, the rest runs.
add_test(NAME campaign.failed_jobs_are_recorded
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/failure_test.sh $<TARGET_FILE:jamcampaign>
                 $<TARGET_FILE:store_digest> ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/failing.json)
set_tests_properties(campaign.failed_jobs_are_recorded PROPERTIES TIMEOUT 120 LABELS mpi)

# What is not a store of this campaign is refused (status 2), untouched, nothing written beside it.
add_test(NAME campaign.foreign_paths_are_refused
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/refusal_test.sh $<TARGET_FILE:jamcampaign>
                 ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/tiny.json)
set_tests_properties(campaign.foreign_paths_are_refused PROPERTIES TIMEOUT 240 LABELS mpi)

# The lock is on the resolved store path: a symbolic link or ".." cannot make two masters.
add_test(NAME campaign.lock_holds_for_every_spelling
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/lock_test.sh $<TARGET_FILE:jamcampaign>
                 ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/tiny.json)
set_tests_properties(campaign.lock_holds_for_every_spelling PROPERTIES TIMEOUT 120 LABELS mpi)

# Damaged checkpoints and results are set aside and their jobs run again: the same numbers.
add_test(NAME campaign.damaged_job_files_heal
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/heal_test.sh $<TARGET_FILE:jamcampaign>
                 $<TARGET_FILE:store_digest> ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/tiny.json)
set_tests_properties(campaign.damaged_job_files_heal PROPERTIES TIMEOUT 180 LABELS mpi)

# Exit statuses: usage errors 2 in every binary, SIGINT/SIGTERM 3 (one rank, jamcampaign-mpirun),
# another campaign's store refused with 2 and no MPI_Abort.
add_test(NAME campaign.exit_statuses
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/exit_status_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/tiny.json)
set_tests_properties(campaign.exit_statuses PROPERTIES TIMEOUT 300 LABELS mpi)

# Watching a run: jamcampaign --status on a running, a stopped and a complete campaign.
add_test(NAME campaign.status_of_a_running_campaign
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run/status_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/tiny.json)
set_tests_properties(campaign.status_of_a_running_campaign PROPERTIES TIMEOUT 240 LABELS mpi)
