find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that open a display retry refused X connections (isrXDisplayRetry.c says why). The shim
# is preloaded into those tests and, through the environment, into the isr and isr-viewer
# processes they start; the product never links it. Under AddressSanitizer its runtime has to
# come first in the preload list.
add_library(isrXDisplayRetry SHARED isrXDisplayRetry.c)
set_target_properties(isrXDisplayRetry PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib" C_VISIBILITY_PRESET default)
target_link_libraries(isrXDisplayRetry PRIVATE ${CMAKE_DL_LIBS})
set(display_preload "${CMAKE_BINARY_DIR}/lib/libisrXDisplayRetry.so")
if(ISR_SANITIZE_ADDRESS)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
    OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(display_preload "${asan_runtime}:${display_preload}")
endif()
set(display_test_environment "LD_PRELOAD=${display_preload}")

add_executable(isrCoreTests
  TestAnimationPlan.cxx
  TestBadInput.cxx
  TestBinAgents.cxx
  TestBinFormat.cxx
  TestChangingSceneFiles.cxx
  TestCli.cxx
  TestClipPlane.cxx
  TestColorMaps.cxx
  TestConvert.cxx
  TestConvertOptions.cxx
  TestJson.cxx
  TestPiecePartition.cxx
  TestScene.cxx
  TestSceneReader.cxx
  TestStagingFolder.cxx
  TestVertexClustering.cxx
  TestDemoScene.cxx
  TestElementFiles.cxx
  TestExpatFix.cxx
  TestISR3D.cxx
  TestISR3DFollow.cxx
  TestISR3DCheckpoints.cxx
  TestQuantitiesOverTime.cxx
  TestRunDifference.cxx
  TestSurfaceProbe.cxx
  TestVesselQuantities.cxx)
target_link_libraries(isrCoreTests PRIVATE
  -Wl,--no-as-needed isrExpatFix
  ISR::Analysis
  ISR::Core
  ISR::Filters
  ISR::Reader
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonTransforms
  VTK::FiltersCore
  VTK::FiltersGeneral
  VTK::FiltersGeometry
  VTK::FiltersModeling
  VTK::FiltersSources
  VTK::IOGeometry
  VTK::IOXML
  GTest::gtest_main)
target_compile_definitions(isrCoreTests PRIVATE ISR_BINARY_DIR="${CMAKE_BINARY_DIR}"
  ISR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISR_EXECUTABLE="$<TARGET_FILE:isr>"
  ISR_READ_VTK_XML="$<TARGET_FILE:isrReadVtkXml>"
  ISR_READ_VTK_XML_WITH_EXPAT_FIX="$<TARGET_FILE:isrReadVtkXmlWithExpatFix>")
add_dependencies(isrCoreTests isr isrXDisplayRetry isrReadVtkXml isrReadVtkXmlWithExpatFix)
gtest_discover_tests(isrCoreTests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${display_test_environment}")

# Reads one VTK XML file in a process of its own, with and without the Expat fix
# (TestConvert.cxx: whether Debian's libexpat still needs it).
add_executable(isrReadVtkXml isrReadVtkXml.cxx)
add_executable(isrReadVtkXmlWithExpatFix isrReadVtkXml.cxx)
foreach(probe isrReadVtkXml isrReadVtkXmlWithExpatFix)
  target_link_libraries(${probe} PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
endforeach()
target_link_libraries(isrReadVtkXmlWithExpatFix PRIVATE -Wl,--no-as-needed isrExpatFix)

# The cache and its IO threads, and the analyses on worker threads through it: a small executable
# of its own, so that the ThreadSanitizer build builds and runs only what has threads.
add_executable(isrCacheTests TestAnalysisThreads.cxx TestCache.cxx TestChangingFiles.cxx)
target_link_libraries(isrCacheTests PRIVATE ISR::Analysis ISR::Core VTK::CommonCore GTest::gtest_main)
target_compile_definitions(isrCacheTests PRIVATE ISR_BINARY_DIR="${CMAKE_BINARY_DIR}" ISR_EXECUTABLE="")
gtest_discover_tests(isrCacheTests DISCOVERY_TIMEOUT 60)

# Rendering: passes measured on synthetic scenes and compared with baselines (testing/baselines).
add_executable(isrRenderTests TestAgentMapper.cxx TestClipCaps.cxx TestColorMapping.cxx TestDepthCueInvariance.cxx TestCutoffLayers.cxx TestCutoffMapper.cxx TestSSAOPass.cxx TestSSAOTiles.cxx TestShadowCubePass.cxx)
target_link_libraries(isrRenderTests PRIVATE
  ISR::Core
  ISR::Passes
  ISR::Reader
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::FiltersGeneral
  VTK::FiltersModeling
  VTK::FiltersSources
  VTK::InteractionStyle
  VTK::RenderingAnnotation
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
  VTK::TestingRendering
  VTK::opengl
  GTest::gtest_main)
vtk_module_autoinit(TARGETS isrRenderTests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
target_compile_definitions(isrRenderTests PRIVATE
  ISR_BINARY_DIR="${CMAKE_BINARY_DIR}" ISR_EXECUTABLE="" ISR_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines")
# Discovery runs the executable, which needs no display to list tests.
add_dependencies(isrRenderTests isrXDisplayRetry)
gtest_discover_tests(isrRenderTests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE
  ENVIRONMENT "${display_test_environment}")

# Ray-traced ambient occlusion and the SSAO pass measured against it (Embree, scripts/setup.sh).
if(NOT ISR_HAVE_EMBREE)
  message(FATAL_ERROR "The tests need Embree 3 (Debian libembree-dev; scripts/setup.sh installs it), "
    "or configure with -DISR_BUILD_TESTING=OFF")
endif()
add_executable(isrAOTests TestAOGroundTruth.cxx)
target_link_libraries(isrAOTests PRIVATE isrAOTruth ISR::Passes VTK::RenderingOpenGL2 VTK::FiltersSources
  VTK::InteractionStyle GTest::gtest_main)
vtk_module_autoinit(TARGETS isrAOTests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
add_dependencies(isrAOTests isrXDisplayRetry)
gtest_discover_tests(isrAOTests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE
  ENVIRONMENT "${display_test_environment}")

# isr-viewer's command line, headless screenshots against baselines.
add_executable(isrViewerCliTests TestAnnotations.cxx TestColorRange.cxx TestSceneClipping.cxx TestSceneProbe.cxx TestSceneReload.cxx TestFrameOutput.cxx TestOptionSchema.cxx TestTranslucency.cxx TestViewerCli.cxx TestViewerCompare.cxx TestViewerExport.cxx TestViewerInvariance.cxx TestViewOptions.cxx TestUploadScheduler.cxx TestResidencyPool.cxx)
target_link_libraries(isrViewerCliTests PRIVATE
  ISR::Core ISR::Export ISR::Passes ISR::Reader ISR::View VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOImage
  VTK::IOXML VTK::IOXMLParser VTK::opengl GTest::gtest_main)
target_compile_definitions(isrViewerCliTests PRIVATE
  ISR_BINARY_DIR="${CMAKE_BINARY_DIR}" ISR_EXECUTABLE="$<TARGET_FILE:isr>"
  ISR_VIEWER_EXECUTABLE="$<TARGET_FILE:isr-viewer>" ISR_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  ISR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(isrViewerCliTests isr-viewer isrXDisplayRetry)
gtest_discover_tests(isrViewerCliTests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE
  ENVIRONMENT "${display_test_environment}")

find_package(Qt5 REQUIRED COMPONENTS Test)
# A Qt Test executable of the window's (isrViewerApp), one ctest test a test function, run
# alone (each opens a window of its own and renders).
function(isr_add_window_tests target source)
  add_executable(${target} ${source})
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${target} PRIVATE isrViewerApp Qt5::Test VTK::RenderingCore VTK::CommonCore)
  add_dependencies(${target} isrXDisplayRetry)
  target_compile_definitions(${target} PRIVATE ISR_BINARY_DIR="${CMAKE_BINARY_DIR}")
  vtk_module_autoinit(TARGETS ${target}
    MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType VTK::GUISupportQt
      VTK::RenderingContextOpenGL2)
  foreach(test_function ${ARGN})
    add_test(NAME isrViewerApp.${test_function} COMMAND ${target} ${test_function})
    set_tests_properties(isrViewerApp.${test_function} PROPERTIES RUN_SERIAL TRUE TIMEOUT 120
      ENVIRONMENT "${display_test_environment}")
  endforeach()
endfunction()

# isr-viewer's window: navigation, panels, settings, screenshots.
isr_add_window_tests(isrViewerAppTests TestViewerApp.cxx
  loadsTheDemoScene sliderChangesTheTimeStep togglesChangeThePipeline grabKeepsThePointUnderTheCursor
  grabOnTheBackgroundPans wheelZoomKeepsThePointUnderTheCursor zoomMovesTheLookAtPointOntoTheSurface
  pinchZoomsAboutItsCentre touchHoldThenDragGrabs corruptSceneShowsAnErrorAndKeepsThePrevious
  droppingASceneFileOpensIt aLargeViewSizeStillFitsTheWindowOnTheScreen screenshotWritesTheRenderArea
  screenshotTakesItsFormatFromTheExtension gpuPoolReplacesProxiesWithoutInput
  settingsPersistUnderTheOptionNames depthCuesHoldOnAnyScaleAndPlace resetShowsAFlatMeshFaceOn
  timelineKeepsItsWidthsWhilePlayingAndStepping helpMenuShowsTheControlsAndTheVersions
  cutoffsTakeTypedValuesAndKeys aLogScaleOverZeroSaysWhereItsColoursStart opacitySlidersSetEachElementsOpacity)
target_link_libraries(isrViewerAppTests PRIVATE VTK::FiltersCore VTK::FiltersSources VTK::IOXML)
target_compile_definitions(isrViewerAppTests PRIVATE ISR_EXECUTABLE="$<TARGET_FILE:isr>"
  ISR_TEST_VERSION="${PROJECT_VERSION}")
add_dependencies(isrViewerAppTests isr)

# The figures and movies the window saves.
isr_add_window_tests(isrViewerFiguresTests TestViewerAppFigures.cxx
  exportAnimationDrawsAtItsSizeAndACancelLeavesNothing savedImagesNeverShowTheFrameTimeOverlay)

# The probe under the cursor.
isr_add_window_tests(isrViewerProbeTests TestViewerAppProbe.cxx
  theStatusBarSaysWhatTheCursorRestsOnAndFollowsTheTimeStep
  theProbeLabelShowsTheSameTextBesideTheCursorAndGoesWhenItLeaves
  ctrlClickPinsAPointWhoseHistoryIsPlottedWithAMarkerOfItsColour)
target_link_libraries(isrViewerProbeTests PRIVATE VTK::ChartsCore)

# View > Quantities.
isr_add_window_tests(isrViewerQuantitiesTests TestViewerAppQuantities.cxx
  theDockMeasuresOnlyOnceShownAndPlotsEachQuantityWithTheCurrentTime
  exportWritesTheCsvOfIsrStats
  aClippedVariantSaysWhatItCannotMeasureAndTheFullOneMeasuresAgain)
target_link_libraries(isrViewerQuantitiesTests PRIVATE VTK::ChartsCore)
target_compile_definitions(isrViewerQuantitiesTests PRIVATE ISR_EXECUTABLE="$<TARGET_FILE:isr>")

# View > Clip Planes.
isr_add_window_tests(isrViewerClippingTests TestViewerAppClipping.cxx
  theMenuShowsThePanelAndAddCutsTheNearHalf fieldsAndSliderMoveTheSelectedPlane
  elementsAndCapsFollowTheirCheckBoxes exportedFramesShowTheCut removeAndReopenClearThePlanes)

# File > Reload and --follow.
isr_add_window_tests(isrViewerReloadTests TestViewerAppReload.cxx
  reloadShowsAddedStepsOnTheTimeline followingPicksUpARewriteAndShowsTheNewestStep
  followingARunningISR3DSimulationShowsWhatEachConversionAdds)
target_compile_definitions(isrViewerReloadTests PRIVATE ISR_EXECUTABLE="$<TARGET_FILE:isr>")

# The settings dialog alone (no window, no scene).
add_executable(isrSettingsDialogTests TestSettingsDialog.cxx)
set_target_properties(isrSettingsDialogTests PROPERTIES AUTOMOC ON)
target_link_libraries(isrSettingsDialogTests PRIVATE isrViewerApp Qt5::Test)
add_dependencies(isrSettingsDialogTests isrXDisplayRetry)
foreach(test_function everySettingHasATypedWidgetWithTheSchemasRangeUnitAndHelp acceptedValuesReachTheOptions
    aDecimalCommaLocaleShowsCommasAndKeepsTheOptionsNumbers)
  add_test(NAME isrViewerApp.${test_function} COMMAND isrSettingsDialogTests ${test_function})
  set_tests_properties(isrViewerApp.${test_function} PROPERTIES ENVIRONMENT "${display_test_environment}")
endforeach()

# The ParaView plugin through pvpython, pvbatch, mpiexec and pvserver (testing/paraview).
if(ISR_BUILD_PARAVIEW_PLUGIN)
  find_program(ISR_PVPYTHON pvpython REQUIRED)
  find_program(ISR_PVBATCH pvbatch REQUIRED)
  find_program(ISR_MPIEXEC NAMES mpiexec mpirun REQUIRED)
  # Each case gets an X server of its own: pvbatch ranks and a pvserver started by the test lost
  # their connection to the shared one now and then (see the note in docs/architecture.md).
  find_program(ISR_XVFB_RUN xvfb-run REQUIRED)
  set(own_display "${ISR_XVFB_RUN}" -a -s "-screen 0 1280x1024x24")
  set(plugin_file "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/ISRViewer/ISRViewer.so")
  set(plugin_script "${CMAKE_CURRENT_SOURCE_DIR}/paraview/isr_plugin_test.py")
  set(plugin_work "${CMAKE_BINARY_DIR}/Testing/paraview")
  set(plugin_arguments "${plugin_file}" "$<TARGET_FILE:isr>" "${plugin_work}" "${CMAKE_CURRENT_SOURCE_DIR}/baselines")
  # OpenMPI refuses root without the two variables (CI runs as root).
  set(plugin_environment "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # Every ParaView process retries refused X connections (isrXDisplayRetry.c says why).
  set(x_retry "$<TARGET_FILE:isrXDisplayRetry>")
  add_library(isrRefuseDisplayProbe SHARED isrRefuseDisplayProbe.c)
  target_link_libraries(isrRefuseDisplayProbe PRIVATE ${CMAKE_DL_LIBS})
  foreach(case reader images clip reload tiles invariance backgrounds materials playback client-server serial-reference)
    add_test(NAME ParaView.${case}
      COMMAND ${own_display} env "LD_PRELOAD=${x_retry}" "${ISR_PVPYTHON}" --dr "${plugin_script}" ${case}
        ${plugin_arguments})
  endforeach()
  # Only the .pvd and quantities cases read VTK XML files, through Debian's Expat: the same fix
  # as our executables (docs/architecture.md), preloaded into pvpython only.
  foreach(case pvd quantities)
    add_test(NAME ParaView.${case}
      COMMAND ${own_display} env "LD_PRELOAD=$<TARGET_FILE:isrExpatFix>:${x_retry}" "${ISR_PVPYTHON}" --dr
        "${plugin_script}" ${case} ${plugin_arguments})
  endforeach()
  add_test(NAME ParaView.parallel
    COMMAND ${own_display} env "LD_PRELOAD=${x_retry}" "${ISR_MPIEXEC}" -x LD_PRELOAD -n 2 "${ISR_PVBATCH}" --dr
      "${plugin_script}" parallel ${plugin_arguments})
  add_test(NAME ParaView.parallel-backgrounds
    COMMAND ${own_display} env "LD_PRELOAD=${x_retry}" "${ISR_MPIEXEC}" -x LD_PRELOAD -n 2 "${ISR_PVBATCH}" --dr
      "${plugin_script}" backgrounds ${plugin_arguments})
  # The second rank's display probe refused: ParaView renders on the first rank alone.
  add_test(NAME ParaView.parallel-rank0-alone
    COMMAND ${own_display} env "LD_PRELOAD=$<TARGET_FILE:isrRefuseDisplayProbe>:${x_retry}" ISR_TEST_REFUSE_PROBE_ON_RANK=1 "${ISR_MPIEXEC}"
      -x LD_PRELOAD -x ISR_TEST_REFUSE_PROBE_ON_RANK -n 2 "${ISR_PVBATCH}" --dr "${plugin_script}" parallel-alone
      ${plugin_arguments})
  # The GUI: File > Open's reader and the ISR View in the GUI's layout (testing/paraview/isr_gui_test.py).
  find_program(ISR_PARAVIEW paraview REQUIRED)
  add_test(NAME ParaView.gui
    COMMAND ${own_display} env "LD_PRELOAD=${x_retry}" "ISR_TEST_PLUGIN=${plugin_file}" "ISR_TEST_ISR=$<TARGET_FILE:isr>"
      "ISR_TEST_WORKDIR=${plugin_work}" "ISR_TEST_BASELINES=${CMAKE_CURRENT_SOURCE_DIR}/baselines"
      "ISR_TEST_SCRIPTS=${CMAKE_CURRENT_SOURCE_DIR}/paraview" "${ISR_PARAVIEW}" --dr
      "--script=${CMAKE_CURRENT_SOURCE_DIR}/paraview/isr_gui_test.py")
  # examples/paraview: the plugin from a user's pvpython script, on a demo scene.
  add_test(NAME Examples.ParaViewScreenshot
    COMMAND ${own_display} env "LD_PRELOAD=${x_retry}" sh -c
      "rm -rf \"$0/demo\" && \"$1\" demo --timesteps 2 \"$0/demo\" >/dev/null && \"$2\" --dr \"$3\" \"$4\" \"$0/demo/scene.isr\" \"$0/example.png\" wss && test -s \"$0/example.png\""
      "${CMAKE_BINARY_DIR}/Testing/paraview-example" "$<TARGET_FILE:isr>" "${ISR_PVPYTHON}"
      "${PROJECT_SOURCE_DIR}/examples/paraview/isr_view_screenshot.py" "${plugin_file}")
  set_tests_properties(Examples.ParaViewScreenshot PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
  # The modules wrapped for Python (cmake/isrPython.cmake), in pvpython.
  add_test(NAME Python.ThePassesFromPythonGiveTheCppExamplesPictureAndTheReaderReadsAScene
    COMMAND ${own_display} env "LD_PRELOAD=${x_retry}" "PYTHONPATH=${ISR_PYTHON_PATH}" sh -c
      "rm -rf \"$0\" && \"$1\" demo --timesteps 1 \"$0/demo\" >/dev/null && \"$2\" --dr \"$3\" \"$4\" \"$0\" \"$0/demo/scene.isr\""
      "${CMAKE_BINARY_DIR}/Testing/python" "$<TARGET_FILE:isr>" "${ISR_PVPYTHON}"
      "${CMAKE_CURRENT_SOURCE_DIR}/python/isr_python_test.py"
      "${PROJECT_SOURCE_DIR}/examples/passes/Baseline/TestPassesImage.png")
  set_tests_properties(Python.ThePassesFromPythonGiveTheCppExamplesPictureAndTheReaderReadsAScene PROPERTIES
    TIMEOUT 300)
  set_tests_properties(ParaView.reader ParaView.images ParaView.invariance ParaView.backgrounds ParaView.materials ParaView.playback
    ParaView.parallel-backgrounds ParaView.client-server ParaView.pvd ParaView.quantities
    ParaView.serial-reference ParaView.parallel ParaView.parallel-rank0-alone ParaView.gui PROPERTIES
    ENVIRONMENT "${plugin_environment}" RUN_SERIAL TRUE TIMEOUT 300)
  set_tests_properties(ParaView.serial-reference PROPERTIES FIXTURES_SETUP isr_paraview_serial)
  set_tests_properties(ParaView.parallel ParaView.parallel-rank0-alone PROPERTIES
    FIXTURES_REQUIRED isr_paraview_serial)
endif()

# The example's regression-image test, the VTK way (a missing baseline fails and leaves the image
# in Testing/Temporary).
add_test(NAME Examples.TestPassesImage
  COMMAND $<TARGET_FILE:TestPassesImage>
    -V "${PROJECT_SOURCE_DIR}/examples/passes/Baseline/TestPassesImage.png" -T "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(Examples.TestPassesImage PROPERTIES ENVIRONMENT "${display_test_environment}")

# The library as a VTK developer uses it: installed into a new prefix, examples/passes configured,
# built and run against it as a separate project (testing/isrPackageConsumer.cmake). Not in
# sanitizer builds, whose libraries a plain consumer cannot link.
if(NOT ISR_SANITIZE_ADDRESS AND NOT ISR_SANITIZE_THREAD AND NOT ISR_BUILD_FUZZERS)
  add_test(NAME Package.AProgramOutsideTheTreeFindsBuildsAndRendersWithTheInstalledLibrary
    COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
      "-DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/passes" "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/package-consumer"
      "-DPVPYTHON=${ISR_PVPYTHON}" "-DPVBATCH=${ISR_PVBATCH}" "-DPYTHON_PACKAGE_DIR=${isr_python_destination}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/isrPackageConsumer.cmake")
  set_tests_properties(Package.AProgramOutsideTheTreeFindsBuildsAndRendersWithTheInstalledLibrary PROPERTIES
    ENVIRONMENT "${display_test_environment}" RUN_SERIAL TRUE TIMEOUT 600)
endif()
