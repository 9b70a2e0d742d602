vtk_module_add_module(ISR::ParaViewView
  CLASSES vtkISRPlaybackRepresentation vtkISRPVRenderView vtkSMISRSceneReaderProxy
  SOURCES vtkISRElementMaterials.cxx
  PRIVATE_HEADERS vtkISRElementMaterials.h)

