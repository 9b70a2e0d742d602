# Turns off Expat's reparse deferral for VTK's XML readers (isrExpatReparseFix.cxx says why;
# docs/security.md weighs it). Only `isr` reads VTK XML files (isr convert), so only `isr` links
# it, first and with its symbols visible, so that its XML_ParserCreate wins for VTK's calls.
add_library(isrExpatFix SHARED isrExpatReparseFix.cxx)
set_target_properties(isrExpatFix PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib" CXX_VISIBILITY_PRESET default)
target_link_libraries(isrExpatFix PRIVATE ${CMAKE_DL_LIBS})
install(TARGETS isrExpatFix LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")

add_executable(isr
  isr.cxx
  isrBench.cxx
  isrBenchCache.cxx
  isrBenchConvert.cxx
  isrBenchISR3D.cxx
  isrBenchCutoff.cxx
  isrBenchCutoffView.cxx
  isrColormapsCommand.cxx
  isrBenchRead.cxx
  isrBenchSSAO.cxx
  isrBenchShadowCube.cxx
  isrBenchSoak.cxx
  isrBenchParaView.cxx
  isrBenchScrub.cxx
  isrBenchPlot.cxx
  isrConvert.cxx
  isrDemo.cxx
  isrInfo.cxx
  isrISR3D.cxx
  isrISR3DRun.cxx
  isrMeshImport.cxx
  isrVerify.cxx)
target_link_libraries(isr PRIVATE
  -Wl,--no-as-needed isrExpatFix
  ISR::Core
  ISR::Passes
  ISR::Reader
  ISR::View
  VTK::ChartsCore
  VTK::cli11
  VTK::CommonCore
  VTK::CommonDataModel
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
install(FILES paraview/isr_bench_paraview.py DESTINATION "${CMAKE_INSTALL_DATADIR}/isr")
