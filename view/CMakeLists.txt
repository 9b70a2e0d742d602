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
  vtkISRTimeLabel
  vtkISRViewAnnotations
  vtkISRViewOptions)

vtk_module_add_module(ISR::View
  CLASSES ${classes}
  SOURCES vtkISRSceneViewClipping.cxx vtkISRSceneViewPresentation.cxx vtkISRSceneViewReload.cxx
  PRIVATE_HEADERS vtkISRResidencyPoolInternals.h vtkISRSceneViewInternals.h)
