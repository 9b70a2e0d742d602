# Plain C++ (namespaces, structs): not wrapped (vtk.module: EXCLUDE_WRAP).
set(classes
  vtkISRPointHistory
  vtkISRQuantitiesTable
  vtkISRRunDifference
  vtkISRStepPairing
  vtkISRSurfaceProbe
  vtkISRVesselQuantities
  vtkISRVesselSections)

vtk_module_add_module(ISR::Analysis
  CLASSES ${classes}
  HEADERS vtkISRCsv.h)
