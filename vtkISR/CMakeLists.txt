set(classes
  vtkISRAnimationPlan
  vtkISRBinFile
  vtkISRBinFormat
  vtkISRBinWriter
  vtkISRCache
  vtkISRChecksum
  vtkISRClipPlane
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
  vtkISRElementFiles
  vtkISRSceneVerify
  vtkISRStagingFolder
  vtkISRSurfaceTopology
  vtkISRVertexClustering
  vtkISRZeroCopy)

# The option schema, compiled into a header every module and front end includes.
include("${PROJECT_SOURCE_DIR}/cmake/isrOptions.cmake")
isr_generate_option_schema("${CMAKE_CURRENT_SOURCE_DIR}/isrOptions.json"
  "${CMAKE_CURRENT_BINARY_DIR}/vtkISROptionSchema.h")

vtk_module_add_module(ISR::Core
  CLASSES ${classes}
  HEADERS vtkISRRandom.h "${CMAKE_CURRENT_BINARY_DIR}/vtkISROptionSchema.h"
  SOURCES vtkISRSceneFields.cxx
  PRIVATE_HEADERS vtkISRSceneFields.h)

