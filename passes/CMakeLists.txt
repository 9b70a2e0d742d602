set(classes
  vtkISRColorMapping
  vtkISRCutoffMapper
  vtkISRPassUtilities
  vtkISRRenderSteps
  vtkISRSSAOPass
  vtkISRShadowCubePass)

vtk_module_add_module(ISR::Passes
  CLASSES ${classes})
