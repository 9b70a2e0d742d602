set(classes
  vtkISRFrameTimes
  vtkISRInteractorStyle
  vtkISRSceneView
  vtkISRViewOptions)

vtk_module_add_module(ISR::View
  CLASSES ${classes})
