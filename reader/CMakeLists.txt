set(classes
  vtkISRBinReader
  vtkISRSceneReader)

vtk_module_add_module(ISR::Reader
  CLASSES ${classes})
