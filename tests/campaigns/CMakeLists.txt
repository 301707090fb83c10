# The campaign files against campaigns/campaign.schema.json with Debian's python3-jsonschema
# (skipped, with the reason, without it; scripts/test installs it).
set(JAM_SYSTEM_PYTHON /usr/bin/python3 CACHE FILEPATH
    "python3 that has Debian's python3-* packages (jsonschema, MDAnalysis)")
add_test(NAME campaigns.schema_accepts_every_campaign
         COMMAND ${JAM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/campaign_schema_test.py
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:jamcampaign>)
set_tests_properties(campaigns.schema_accepts_every_campaign PROPERTIES TIMEOUT 240
                     SKIP_RETURN_CODE 77)

# campaigns/studies/make_variants.py: every knob changes what it governs and nothing else.
add_test(NAME campaigns.studies.make_variants_changes_only_its_knob
         COMMAND ${JAM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/studies/make_variants_test.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(campaigns.studies.make_variants_changes_only_its_knob PROPERTIES TIMEOUT 120)
