vtk_module_add_module(ISR::ParaViewView
  CLASSES vtkISRPVRenderView
  SOURCES vtkISRElementMaterials.cxx
  PRIVATE_HEADERS vtkISRElementMaterials.h)

