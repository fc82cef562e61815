# Image regression tests (label `image`, DESIGN.md "Testing layers"): figures are drawn
# off-screen with DISPLAY unset and compared with tests/baselines/<NAME>.png by
# 1 - mean SSIM (tests/image/ImageCompare.h, where the scale is documented; the default
# threshold 0.01 fails a changed title or field and passes rendering noise). A missing or mismatched baseline leaves the image drawn (and a
# difference image) in <build>/tests/image/<NAME>/ and the test fails; look at the image,
# and if it is right copy it to tests/baselines/<NAME>.png and commit it.
include(KeelsonOsmesa)

add_executable(keelson-render-test RenderTestMain.cpp ImageCompare.cpp)
target_link_libraries(keelson-render-test PRIVATE keelson_io keelson_warnings)
keelson_link_osmesa(keelson-render-test)

set(KEELSON_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../baselines")
set(KEELSON_IMAGE_THRESHOLD 0.01)

# keelson_add_image_test(NAME <name> DATA damBreak2D|tank3D ARGS <figure spec>
#                        [THRESHOLD <1 - SSIM>])
function(keelson_add_image_test)
  cmake_parse_arguments(arg "" "NAME;DATA;ARGS;THRESHOLD" "" ${ARGN})
  if(NOT arg_NAME OR NOT arg_DATA OR NOT arg_ARGS)
    message(FATAL_ERROR "keelson_add_image_test needs NAME, DATA and ARGS")
  endif()
  if(NOT arg_THRESHOLD)
    set(arg_THRESHOLD ${KEELSON_IMAGE_THRESHOLD})
  endif()
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${arg_NAME}")
  add_test(NAME image.render.${arg_NAME}
    COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
            $<TARGET_FILE:keelson-render-test> image-test ${arg_DATA} "${arg_ARGS}"
            "${KEELSON_BASELINE_DIR}/${arg_NAME}.png" "${out}" ${arg_THRESHOLD})
  set_tests_properties(image.render.${arg_NAME} PROPERTIES LABELS image TIMEOUT 60
    ENVIRONMENT "OMP_NUM_THREADS=1;LP_NUM_THREADS=2")
endfunction()

# Baselines are 400x250: small to store and fast to draw, large enough to tell figures apart.
keelson_add_image_test(NAME damBreakSliceAlpha DATA damBreak2D
  ARGS "kind=slice,field=alpha,time=0.1,size=400x250")
keelson_add_image_test(NAME damBreakSliceVelocity DATA damBreak2D
  ARGS "kind=slice,field=U,vectors=on,size=400x250")
keelson_add_image_test(NAME damBreakSlicePressure DATA damBreak2D
  ARGS "kind=slice,field=p_rgh,time=0.05,size=400x250")
keelson_add_image_test(NAME tankSurfaceIso DATA tank3D
  ARGS "kind=surface,camera=iso,size=400x250")
keelson_add_image_test(NAME tankSliceSide DATA tank3D
  ARGS "kind=slice,field=p,camera=side,size=400x250")
keelson_add_image_test(NAME monitorsResiduals DATA damBreak2D
  ARGS "kind=residuals,size=400x250")
keelson_add_image_test(NAME monitorsMotions DATA damBreak2D
  ARGS "kind=motions,size=400x250")
keelson_add_image_test(NAME comparisonFront DATA damBreak2D
  ARGS "kind=comparison,computed=front.csv,x=T,y=Z,reference=reference.csv,where=series=1,label=computed,reflabel=reference,size=400x250")

# The comparison itself must tell pictures apart: two different baselines must differ by
# more than the threshold (a baseline replaced by another picture fails its test), and a
# baseline must match itself exactly.
add_test(NAME image.compare.differentPicturesFail
  COMMAND keelson-render-test differ "${KEELSON_BASELINE_DIR}/damBreakSliceAlpha.png"
          "${KEELSON_BASELINE_DIR}/damBreakSlicePressure.png" ${KEELSON_IMAGE_THRESHOLD})
add_test(NAME image.compare.samePicturePasses
  COMMAND keelson-render-test compare "${KEELSON_BASELINE_DIR}/tankSurfaceIso.png"
          "${KEELSON_BASELINE_DIR}/tankSurfaceIso.png" 0)
# No usable OpenGL context must end in an error at once, never a hang.
add_test(NAME image.offscreen.noContextIsAnError
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:keelson-render-test> no-context)
# An executable linked without keelson_link_osmesa() must get an explanation, not a crash.
add_executable(keelson-render-unlinked-test WithoutStandInsMain.cpp)
target_link_libraries(keelson-render-unlinked-test PRIVATE keelson_offscreen keelson_warnings
  "${OSMESA_LIBRARY}")
add_test(NAME image.offscreen.wrongLinkIsAnError
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:keelson-render-unlinked-test>)
set_tests_properties(image.compare.differentPicturesFail image.compare.samePicturePasses
  image.offscreen.noContextIsAnError image.offscreen.wrongLinkIsAnError
  PROPERTIES LABELS image TIMEOUT 20)

# The speed target of issue 5 (a 1600x1000 free-surface figure of a 100k-cell result in
# under 2 s, pipeline included). Timing depends on the machine's load, so it is a
# validation test, not a CI one: ctest -L validation -R render
add_executable(keelson-render-benchmark ../benchmarks/render/RenderBenchmark.cpp)
target_link_libraries(keelson-render-benchmark PRIVATE keelson_io keelson_warnings)
keelson_link_osmesa(keelson-render-benchmark)
add_test(NAME validation.render.freeSurface100kCellsUnder2s
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:keelson-render-benchmark>
          --cells 100000 --repeat 3 --max-seconds 2
          --keep "${CMAKE_CURRENT_BINARY_DIR}/benchmark")
set_tests_properties(validation.render.freeSurface100kCellsUnder2s PROPERTIES
  LABELS validation TIMEOUT 300)
