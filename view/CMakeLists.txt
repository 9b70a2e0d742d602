# vtkObject classes, wrapped for Python (cmake/isrPython.cmake).
set(classes
  vtkISRInteractorStyle
  vtkISRResidencyPool
  vtkISRResidentMapper
  vtkISRSceneView)
# Plain C++ (namespaces, structs).
set(plain_classes
  vtkISRCameraViews
  vtkISRColorRange
  vtkISRFrameTimes
  vtkISRGPUFrameTimes
  vtkISRHeapPolicy
  vtkISRScreenshot
  vtkISRUploadBudget
  vtkISRUploadScheduler
  vtkISRTimeLabel
  vtkISRViewAnnotations
  vtkISRViewOptions)

vtk_module_add_module(ISR::View
  CLASSES ${classes}
  NOWRAP_CLASSES ${plain_classes}
  SOURCES vtkISRSceneViewClipping.cxx vtkISRSceneViewPresentation.cxx vtkISRSceneViewProbe.cxx
    vtkISRSceneViewReload.cxx
  PRIVATE_HEADERS vtkISRResidencyPoolInternals.h vtkISRSceneViewInternals.h)
