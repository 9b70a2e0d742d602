set(classes
  vtkISRBinReader)

vtk_module_add_module(ISR::Reader
  CLASSES ${classes})
