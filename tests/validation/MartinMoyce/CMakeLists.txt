# Martin & Moyce (1952) dam-break validation (issue 3): the mesh sequence of
# resources/cases/martinMoyce/ against the 2.25-inch series; tens of minutes on one core,
# so label validation (not CI). Figures and the table land in this folder of the build tree.
if(TARGET keelson-batch)
  add_test(NAME validation.MartinMoyce.surgeFront
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh
            --keelson-batch $<TARGET_FILE:keelson-batch>
            --output ${CMAKE_CURRENT_BINARY_DIR}/results
            --data ${KEELSON_SHARED_DIR}/validation/martin-moyce-1952.csv)
  set_tests_properties(validation.MartinMoyce.surgeFront PROPERTIES
    LABELS validation
    TIMEOUT 3600
    ENVIRONMENT OMP_NUM_THREADS=1)
endif()
