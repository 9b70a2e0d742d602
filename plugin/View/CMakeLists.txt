vtk_module_add_module(ISR::ParaViewView
  CLASSES vtkISRPVRenderView)

