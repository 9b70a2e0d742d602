set(classes
  vtkISRBinFile
  vtkISRBinFormat
  vtkISRBinWriter
  vtkISRCache
  vtkISRChecksum
  vtkISRColorMaps
  vtkISRDemoScene
  vtkISRErrorCollector
  vtkISRFileStamp
  vtkISRJson
  vtkISRMappedFile
  vtkISRMappingGuard
  vtkISRMeshBuffer
  vtkISRPiecePartition
  vtkISRPrefetchPlan
  vtkISRReplaceFile
  vtkISRScene
  vtkISRSceneRequests
  vtkISRSceneVerify
  vtkISRStagingFolder
  vtkISRVertexClustering
  vtkISRZeroCopy)

# The option schema, compiled into a header every module and front end includes.
include("${PROJECT_SOURCE_DIR}/cmake/isrOptions.cmake")
isr_generate_option_schema("${CMAKE_CURRENT_SOURCE_DIR}/isrOptions.json"
  "${CMAKE_CURRENT_BINARY_DIR}/vtkISROptionSchema.h")

vtk_module_add_module(ISR::Core
  CLASSES ${classes}
  HEADERS vtkISRRandom.h "${CMAKE_CURRENT_BINARY_DIR}/vtkISROptionSchema.h")

# Not part of the module: shims that every executable links first (see each file's comment),
# with their symbols visible so that their definitions win.
function(isr_add_link_first_shim name source language)
  add_library(${name} SHARED ${source})
  set_target_properties(${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib"
    ${language}_VISIBILITY_PRESET default)
  target_link_libraries(${name} PRIVATE ${CMAKE_DL_LIBS})
  install(TARGETS ${name} LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
endfunction()
isr_add_link_first_shim(isrExpatFix isrExpatReparseFix.cxx CXX)
# Retries refused X connections.
isr_add_link_first_shim(isrXDisplayRetry isrXDisplayRetry.c C)
