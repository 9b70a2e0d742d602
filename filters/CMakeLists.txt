set(classes
  vtkISRQuantitiesOverTime)

vtk_module_add_module(ISR::Filters
  CLASSES ${classes})
