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
# An option's value of the wrong kind is a usage error naming it, not an abort.
keelson_cli_test(runThreadsNotANumber 1 "option --threads needs a whole number of at least 1, not 'abc'" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/damBreak/damBreak.json --threads abc)
keelson_cli_test(runEndTimeNotANumber 1 "--end-time 'soon' is not a number" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/damBreak/damBreak.json --end-time soon)
keelson_cli_test(shortRun 0 "monitors: .*monitors.csv" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/damBreak/damBreak.json --end-time 0.02 --results ${work}/shortRun)
keelson_cli_test(motionUnknownPatch 10 "motionUnknownPatch.json:[^/]*/motion/patches/0: the mesh has no patch 'hull'" ${batch} run ${cases}/motionUnknownPatch.json --results ${work}/motionUnknownPatch)
keelson_cli_test(floatingBoxShortRun 0 "motion: translation free along earth y" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/floatingBox/floatingBox.json --end-time 0.004 --results ${work}/floatingBoxShortRun)
keelson_cli_test(diskHubBeyondTip 10 "diskHubBeyondTip.json: /propulsion/actuatorDisks/0/tipRadius: 0.1 is not beyond hubRadius 0.12" ${batch} run ${cases}/diskHubBeyondTip.json --results ${work}/diskHubBeyondTip)
keelson_cli_test(actuatorDiskChannelShortRun 0 "actuator disk propeller: prescribed T 7.854 N, Q 0.1571 N m; [0-9]+ cells, 100 % of T and 100 % of Q inside the mesh; earth frame" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/actuatorDiskChannel/actuatorDiskChannel.json --end-time 0.2 --results ${work}/actuatorDiskChannelShortRun)
# keelson-batch hydrostatics on a 2 m x 1 m x 1 m box (keel z = 0, fresh water 1000 kg/m^3):
# at draft T the exact values are V = 2 T m^3, A_wp = 2 m^2, S = 2 + 6 T m^2, C_b = C_wp = 1,
# BM_T = (L B^3/12)/V = 1/(12 T) m; at T = 0.5 m: V = 1, mass 1000 kg, VCB 0.25, S = 5,
# BM_T = 0.166667, BM_L = (B L^3/12)/V = 0.666667, KM_T = 0.416667 (printed to 6 digits).
# Free floating with m = 1000 kg, LCG = 0.1 m, KG = 0.3 m: the wall-sided box keeps V = L B T
# at the station x = 0 (T = 0.5 m), and B lies on the vertical through G when, with t = tan(trim),
# LCG = t (BM_L + T/2 - KG) + t^3 BM_L/2 (x_B = t BM_L, z_B = T/2 + t^2 BM_L/2): trim 9.08749 deg.
keelson_cli_test(hydrostaticsBox 0 " 0\\.5 +1 +1000 +0 +0\\.25 +2 +0 +5 +1 +1 +1 +1 +0\\.166667 +0\\.666667 +0\\.416667 *.*equilibrium for mass 1000 kg.*: draft 0\\.5 m at x = 0 m, trim 9\\.08749 deg.*hydrostatics: .*hydrostaticsBox\\.csv" ${batch} hydrostatics ${cases}/hydrostaticsBox.json --drafts 0.25:1:0.25 --mass 1000 --lcg 0.1 --kg 0.3 --output ${work}/hydrostaticsBox.csv)
keelson_cli_test(hydrostaticsOpenHull 16 "hydrostaticsOpenHull.json: /geometry/surfaces/0 \\(boxOpenTop.stl\\): hydrostatics of 'hull' need a closed surface \\(a volume\\), but it has 4 open edges" ${batch} hydrostatics ${cases}/hydrostaticsOpenHull.json --output ${work}/hydrostaticsOpenHull.csv)
keelson_cli_test(hydrostaticsNoGeometry 5 "hydrostaticsNoGeometry.json: /geometry/surfaces: the case has no surfaces" ${batch} hydrostatics ${cases}/hydrostaticsNoGeometry.json)
keelson_cli_test(hydrostaticsDraftAboveHull 8 "hydrostaticsBox.json: --drafts 0.5:2:0.5: the drafts must lie above the keel \\(> 0 m\\) and within the hull's depth 1 m" ${batch} hydrostatics ${cases}/hydrostaticsBox.json --drafts 0.5:2:0.5 --output ${work}/hydrostaticsDraftAboveHull.csv)
keelson_cli_test(hydrostaticsMissingSurface 2 "hydrostaticsMissingSurface.json: /geometry/surfaces/1/file: surface file .*no-such-hull.stl does not exist" ${batch} hydrostatics ${cases}/hydrostaticsMissingSurface.json)
keelson_cli_test(hydrostaticsBoxSinks 17 "hydrostaticsBox.json: free-floating equilibrium: .*the mass 3000 kg is not less than the buoyancy of the fully submerged hull \\(2000 kg" ${batch} hydrostatics ${cases}/hydrostaticsBox.json --mass 3000 --lcg 0 --kg 0.3 --output ${work}/hydrostaticsBoxSinks.csv)
keelson_cli_test(floatingSphereShortRun 0 "case floatingSphere: 7696 cells" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/floatingSphere/floatingSphere.json --end-time 0.003 --results ${work}/floatingSphereShortRun)
# The same box with trim, KG, mass, LCG and the draft range taken from its /hydrostatics.
keelson_cli_test(hydrostaticsCaseDefaults 0 " 0\\.5 +1 +1000 +0 +0\\.25 +2 +0 +5 +1 +1 +1 +1 +0\\.166667 +0\\.666667 +0\\.416667 *.*equilibrium for mass 1000 kg.*: draft 0\\.5 m at x = 0 m, trim 9\\.08749 deg" ${batch} hydrostatics ${cases}/hydrostaticsBoxDefaults.json --output ${work}/hydrostaticsCaseDefaults.csv)
# keelson-batch domain around the box (x -1..1, y -0.5..0.5, keel z = 0) at draft 0.5 m and
# Fr 0.2: L_pp = 2 m, U = 0.2 sqrt(9.81 x 2) = 0.885889 m/s, Re = U L / 1e-6 = 1.77178e6,
# lambda = 2 pi Fr^2 L = 0.502655 m; the half box from x = -1 - 3 L to 1 + 1.5 L, y 0..1.5 L,
# z from 0.5 - 1.5 L to 0.5 + 0.5 L.
keelson_cli_test(domainBox 0 "L_pp 2 m .*beam at the waterline 1 m, waterline z = 0\\.5 m.*U 0\\.885889 m/s, Fr 0\\.2, Re 1\\.77178e\\+06.*wavelength 0\\.502655 m.*box \\(half domain\\): \\(-7, 0, -2\\.5\\) to \\(4, 3, 1\\.5\\) m" ${batch} domain ${cases}/domainBox.json)
keelson_cli_test(domainNoWaterline 12 "domainNoWaterline.json: /domain/waterline: no waterline; give /domain/waterline \\[m\\] or the hull's draft in /hydrostatics/draft" ${batch} domain ${cases}/domainNoWaterline.json)
keelson_cli_test(domainMissing 12 "hydrostaticsBox.json: /domain: the case has no towing-tank domain" ${batch} domain ${cases}/hydrostaticsBox.json)
# The water entry's axisymmetric wedge case (issue 6) sets up, with the sphere started 1.1 m
# above where it was meshed (the mesh moved there) and its wave-damping zone,
# and takes its first steps.
keelson_cli_test(waterEntryShortRun 0 "mesh: 14224 cells.*motion: the body starts displaced by .0, 0, 1.1. m.*motion: translation free along earth z.*wave damping 'tankWall': distance from the axis through .0, 0, 0. m along .0, 0, 1., from 3 m to 8 m, rate up to 3 1/s" ${batch} run ${PROJECT_SOURCE_DIR}/resources/cases/waterEntry/waterEntry.json --end-time 0.01 --results ${work}/waterEntryShortRun)
# export-openfoam (issue 3: a Keelson mesh runs in OpenFOAM): the dam break with its
# mesh, fields and settings; a moving body refused; a folder in use left alone. That
# interFoam runs the exported case as Keelson does: validation.benchmarks.damBreakExportedToInterFoam.
add_test(NAME cli.exportOpenFoam
  COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${batch};export-openfoam;${PROJECT_SOURCE_DIR}/resources/cases/damBreak/damBreak.json;${work}/exportOpenFoam;--ranks;2"
          -DEXPECT_STATUS=0 -DCLEAN=${work}/exportOpenFoam
          "-DEXPECT_REGEX=2268 cells written as an interFoam case \\(OpenFOAM v1912\\) in .*exportOpenFoam.*constant/polyMesh/faces.*0/alpha.water.*system/decomposeParDict.*note: /solver/pressure/preconditioner: p_rgh is solved by OpenFOAM's GAMG.*run it: .*exportOpenFoam/Allrun"
          -DWORKDIR=${work} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunAndCheck.cmake)
set_tests_properties(cli.exportOpenFoam PROPERTIES LABELS unit ENVIRONMENT "DISPLAY=;OMP_NUM_THREADS=1")
keelson_cli_test(exportOpenFoamMovingBody 12 "floatingBox.json: /motion: a moving body \\(6-DoF motion and mesh motion\\) is not exported to OpenFOAM" ${batch} export-openfoam ${PROJECT_SOURCE_DIR}/resources/cases/floatingBox/floatingBox.json ${work}/exportOpenFoamMovingBody)
keelson_cli_test(exportOpenFoamFolderInUse 2 "the folder exists and is not empty; export into a new folder \\(nothing in this one was changed\\)" ${batch} export-openfoam ${PROJECT_SOURCE_DIR}/resources/cases/damBreak/damBreak.json ${cases})
keelson_cli_test(exportOpenFoamRanks 1 "option --ranks needs a whole number of at least 1, not 'two'" ${batch} export-openfoam ${PROJECT_SOURCE_DIR}/resources/cases/damBreak/damBreak.json ${work}/exportOpenFoamRanks --ranks two)
keelson_cli_test(importOpenFoamNotACase 2 "cases: not an OpenFOAM case \\(no constant/polyMesh folder\\)" ${batch} import-openfoam ${cases} ${work}/importOpenFoamNotACase)
# Figures are drawn by the child keelson-figures, so that keelson-batch maps no OpenGL
# library (issue 3, peak memory): the child's pictures, its errors, and the libraries.
add_test(NAME cli.batchLoadsNoRenderingLibrary
  COMMAND ${CMAKE_COMMAND} -DBATCH=${batch} -DFIGURES=$<TARGET_FILE:keelson-figures>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckNoOpenGl.cmake)
add_test(NAME cli.renderInChild
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
          ${CMAKE_COMMAND} -DBATCH=${batch} -DRENDER_TEST=$<TARGET_FILE:keelson-render-test>
          -DBASELINE=${PROJECT_SOURCE_DIR}/tests/baselines/damBreakSliceAlpha.png
          -DTHRESHOLD=0.01 -DWORKDIR=${work} -P ${CMAKE_CURRENT_SOURCE_DIR}/RenderInChild.cmake)
add_test(NAME cli.runWithFigures
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
          ${CMAKE_COMMAND} -DBATCH=${batch}
          -DCASE=${PROJECT_SOURCE_DIR}/resources/cases/damBreak/damBreak.json
          -DWORKDIR=${work} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunWithFigures.cmake)
set_tests_properties(cli.batchLoadsNoRenderingLibrary PROPERTIES LABELS unit)
set_tests_properties(cli.renderInChild cli.runWithFigures PROPERTIES LABELS image TIMEOUT 60
  ENVIRONMENT "OMP_NUM_THREADS=1;LP_NUM_THREADS=2")
