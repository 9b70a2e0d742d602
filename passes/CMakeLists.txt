set(classes
  vtkISRPassUtilities
  vtkISRRenderSteps
  vtkISRSSAOPass)

vtk_module_add_module(ISR::Passes
  CLASSES ${classes})
