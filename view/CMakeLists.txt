set(classes
  vtkISRCameraViews
  vtkISRFrameTimes
  vtkISRInteractorStyle
  vtkISRSceneView
  vtkISRScreenshot
  vtkISRViewOptions)

vtk_module_add_module(ISR::View
  CLASSES ${classes})
