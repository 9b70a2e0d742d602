# Turns off Expat's reparse deferral for VTK's XML readers (isrExpatReparseFix.cxx says why;
# docs/security.md weighs it). Only `isr` reads VTK XML files (isr convert), so only `isr` links
# it, first and with its symbols visible, so that its XML_ParserCreate wins for VTK's calls.
add_library(isrExpatFix SHARED isrExpatReparseFix.cxx)
set_target_properties(isrExpatFix PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib" CXX_VISIBILITY_PRESET default)
target_link_libraries(isrExpatFix PRIVATE ${CMAKE_DL_LIBS})
install(TARGETS isrExpatFix LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")

# Ray-traced ambient occlusion, the reference `isr bench ao` and the AO tests measure the SSAO
# passes against. Embree 3 (Debian libembree-dev) is optional for the product: without it the
# suite says what is missing. The tests need it (scripts/setup.sh installs it).
find_package(embree 3 CONFIG QUIET)
set(ISR_HAVE_EMBREE ${embree_FOUND} PARENT_SCOPE)
if(embree_FOUND)
  add_library(isrAOTruth STATIC isrAOGroundTruth.cxx isrAOCases.cxx)
  set_target_properties(isrAOTruth PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(isrAOTruth PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(isrAOTruth PUBLIC embree ISR::Core VTK::CommonCore VTK::CommonDataModel
    VTK::CommonTransforms VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::RenderingCore)
  set(isr_ao_sources isrBenchAO.cxx)
else()
  message(STATUS "Embree 3 not found (Debian libembree-dev): isr bench ao and the AO tests are not built")
  set(isr_ao_sources isrBenchAOUnavailable.cxx)
endif()

add_executable(isr
  isr.cxx
  isrBench.cxx
  ${isr_ao_sources}
  isrBenchCache.cxx
  isrBenchClip.cxx
  isrBenchConvert.cxx
  isrBenchAgents.cxx
  isrBenchISR3D.cxx
  isrBenchCutoff.cxx
  isrBenchCutoffView.cxx
  isrColormapsCommand.cxx
  isrBenchRead.cxx
  isrBenchSSAO.cxx
  isrBenchShadowCube.cxx
  isrBenchSoak.cxx
  isrBenchParaView.cxx
  isrBenchProbe.cxx
  isrBenchScrub.cxx
  isrBenchPlot.cxx
  isrConvert.cxx
  isrConvertRun.cxx
  isrDemo.cxx
  isrInfo.cxx
  isrISR3D.cxx
  isrISR3DCheckpoint.cxx
  isrISR3DRecord.cxx
  isrISR3DRun.cxx
  isrMeshImport.cxx
  isrProbe.cxx
  isrStats.cxx
  isrCompare.cxx
  isrDifferenceScene.cxx
  isrVerify.cxx)
target_link_libraries(isr PRIVATE
  -Wl,--no-as-needed isrExpatFix
  $<$<BOOL:${embree_FOUND}>:isrAOTruth>
  ISR::Analysis
  ISR::Core
  ISR::Passes
  ISR::Reader
  ISR::View
  VTK::ChartsCore
  VTK::cli11
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonSystem
  VTK::FiltersCore
  VTK::FiltersGeometry
  VTK::FiltersSources
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML
  VTK::IOXMLParser
  VTK::ImagingHybrid
  VTK::IOImage
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
  VTK::InteractionStyle
  VTK::RenderingContextOpenGL2
  VTK::ViewsContext2D)
vtk_module_autoinit(TARGETS isr MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType
  VTK::RenderingContextOpenGL2)
install(TARGETS isr RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
target_compile_definitions(isr PRIVATE ISR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(FILES paraview/isr_bench_common.py paraview/isr_bench_export.py paraview/isr_bench_paraview.py
  paraview/isr_bench_probe.py
  DESTINATION "${CMAKE_INSTALL_DATADIR}/isr")
