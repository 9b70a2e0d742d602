set(classes
  vtkISRCapMask
  vtkISRClipShader
  vtkISRColorMapping
  vtkISRCutoffLayersPass
  vtkISRCutoffMapper
  vtkISRFrameKey
  vtkISRPassUtilities
  vtkISRRenderSteps
  vtkISRScalarBarCutoff
  vtkISRSSAOPass
  vtkISRShadowCubePass)

vtk_module_add_module(ISR::Passes
  CLASSES ${classes}
  PRIVATE_CLASSES vtkISRSSAOShaders)
