set(classes
  vtkISRCameraViews
  vtkISRColorRange
  vtkISRFrameTimes
  vtkISRGPUFrameTimes
  vtkISRHeapPolicy
  vtkISRInteractorStyle
  vtkISRResidencyPool
  vtkISRResidentMapper
  vtkISRSceneView
  vtkISRScreenshot
  vtkISRUploadBudget
  vtkISRUploadScheduler
  vtkISRViewOptions)

vtk_module_add_module(ISR::View
  CLASSES ${classes}
  PRIVATE_HEADERS vtkISRResidencyPoolInternals.h vtkISRSceneViewInternals.h)
