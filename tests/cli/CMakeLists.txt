# Command-line tests of keelson-batch: bad input gives distinct clear messages and exit
# statuses (issue 2), and a short real run writes what it says it wrote.
set(batch $<TARGET_FILE:keelson-batch>)
set(cases "${CMAKE_CURRENT_SOURCE_DIR}/cases")
set(work "${CMAKE_CURRENT_BINARY_DIR}")

function(keelson_cli_test name status regex)
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN}" -DEXPECT_STATUS=${status}
            "-DEXPECT_REGEX=${regex}" -DWORKDIR=${work}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/RunAndCheck.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS unit ENVIRONMENT "DISPLAY=;OMP_NUM_THREADS=1")
endfunction()

keelson_cli_test(help 0 "Exit status" ${batch} --help)
keelson_cli_test(version 0 "keelson-batch [0-9]+\\.[0-9]+" ${batch} --version)
keelson_cli_test(unknownCommand 1 "unknown command 'frobnicate'" ${batch} frobnicate)
keelson_cli_test(missingCase 2 "does-not-exist.json" ${batch} run ${cases}/does-not-exist.json)
keelson_cli_test(truncatedCase 3 "truncated.json:[0-9]+:[0-9]+: malformed JSON" ${batch} run ${cases}/truncated.json)
keelson_cli_test(wrongType 7 "wrongType.json: /solver/endTime: expected a number" ${batch} run ${cases}/wrongType.json)
keelson_cli_test(unknownKey 6 "unknownKey.json: /solver: unknown key 'maxCourant'; did you mean 'maxCo'" ${batch} run ${cases}/unknownKey.json)
keelson_cli_test(missingPatch 6 "/boundaryConditions/roof: the mesh has no patch 'roof'" ${batch} run ${cases}/missingPatch.json --results ${work}/missingPatch)
keelson_cli_test(shortRun 0 "monitors: .*monitors.csv" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/damBreak/damBreak.json --end-time 0.02 --results ${work}/shortRun)
keelson_cli_test(motionUnknownPatch 10 "motionUnknownPatch.json:[^/]*/motion/patches/0: the mesh has no patch 'hull'" ${batch} run ${cases}/motionUnknownPatch.json --results ${work}/motionUnknownPatch)
keelson_cli_test(floatingBoxShortRun 0 "motion: translation free along earth y" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/floatingBox/floatingBox.json --end-time 0.004 --results ${work}/floatingBoxShortRun)
keelson_cli_test(diskHubBeyondTip 10 "diskHubBeyondTip.json: /propulsion/actuatorDisks/0/tipRadius: 0.1 is not beyond hubRadius 0.12" ${batch} run ${cases}/diskHubBeyondTip.json --results ${work}/diskHubBeyondTip)
keelson_cli_test(actuatorDiskChannelShortRun 0 "actuator disk propeller: prescribed T 7.854 N, Q 0.1571 N m; [0-9]+ cells, 100 % of T and 100 % of Q inside the mesh; earth frame" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/actuatorDiskChannel/actuatorDiskChannel.json --end-time 0.2 --results ${work}/actuatorDiskChannelShortRun)
