# vtkObject classes, wrapped for Python (cmake/isrPython.cmake).
set(classes
  vtkISRAgentMapper
  vtkISRCapMask
  vtkISRCutoffLayersPass
  vtkISRCutoffMapper
  vtkISRScalarBarCutoff
  vtkISRSSAOPass
  vtkISRShadowCubePass)
# Plain C++ (namespaces, structs).
set(plain_classes
  vtkISRClipShader
  vtkISRColorMapping
  vtkISRFrameKey
  vtkISRPassUtilities
  vtkISRRenderSteps)

vtk_module_add_module(ISR::Passes
  CLASSES ${classes}
  NOWRAP_CLASSES ${plain_classes}
  PRIVATE_CLASSES vtkISRSSAOShaders)
