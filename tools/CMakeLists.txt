add_executable(isr
  isr.cxx
  isrBench.cxx
  isrBenchCache.cxx
  isrBenchRead.cxx
  isrConvert.cxx
  isrDemo.cxx
  isrInfo.cxx
  isrMeshImport.cxx
  isrVerify.cxx)
target_link_libraries(isr PRIVATE
  -Wl,--no-as-needed isrExpatFix
  ISR::Core
  ISR::Reader
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::FiltersCore
  VTK::FiltersGeometry
  VTK::IOGeometry
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML
  VTK::IOXMLParser)
install(TARGETS isr RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
