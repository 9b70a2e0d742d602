# The ParaView plugin: the ISR readers and ISR Quantities Over Time (client-server wrapped from
# ISR::Reader and ISR::Filters), the ISR View (module ISR::ParaViewView, built here) and the
# colormap presets, registered on load.
paraview_add_plugin(ISRViewer
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES ISR::Reader ISR::Filters ISR::ParaViewView
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/View/vtk.module"
  SERVER_MANAGER_XML ISRReaders.xml ISRFilters.xml View/ISRView.xml View/ISRSurface.xml
  SOURCES isrParaViewPresets.cxx
  INITIALIZERS isr_paraview_register_presets
  EXTRA_INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}/isrParaViewPresets.h"
  XML_DOCUMENTATION OFF)
target_link_libraries(ISRViewer PRIVATE ISR::Core ParaView::RemotingViews)
