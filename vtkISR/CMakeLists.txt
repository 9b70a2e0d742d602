set(classes
  vtkISRBinFile
  vtkISRBinFormat
  vtkISRBinWriter
  vtkISRCache
  vtkISRChecksum
  vtkISRColorMaps
  vtkISRDemoScene
  vtkISRJson
  vtkISRMappedFile
  vtkISRMeshBuffer
  vtkISRPrefetchPlan
  vtkISRScene
  vtkISRSceneRequests
  vtkISRSceneVerify
  vtkISRZeroCopy)

vtk_module_add_module(ISR::Core
  CLASSES ${classes}
  HEADERS vtkISRRandom.h)

# Not part of the module: a shim that every executable links first (see the file's comment).
add_library(isrExpatFix SHARED isrExpatReparseFix.cxx)
set_target_properties(isrExpatFix PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib"
  CXX_VISIBILITY_PRESET default)
target_link_libraries(isrExpatFix PRIVATE ${CMAKE_DL_LIBS})
install(TARGETS isrExpatFix LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
# The same way: retries refused X connections (see the file's comment).
add_library(isrXDisplayRetry SHARED isrXDisplayRetry.c)
set_target_properties(isrXDisplayRetry PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib"
  C_VISIBILITY_PRESET default)
target_link_libraries(isrXDisplayRetry PRIVATE ${CMAKE_DL_LIBS})
install(TARGETS isrXDisplayRetry LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
