# Water entry of a sphere (issue 6): the adaptive reference run and the fixed-step runs of
# the time-step study in resources/cases/waterEntry/; about an hour on one core, so
# label validation (not CI). Figures and the summary land in this folder of the build tree.
if(TARGET keelson-batch)
  add_test(NAME validation.WaterEntry.sphere
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh
            --keelson-batch $<TARGET_FILE:keelson-batch>
            --output ${CMAKE_CURRENT_BINARY_DIR}/results)
  set_tests_properties(validation.WaterEntry.sphere PROPERTIES
    LABELS validation
    TIMEOUT 7200
    ENVIRONMENT OMP_NUM_THREADS=1)
endif()
