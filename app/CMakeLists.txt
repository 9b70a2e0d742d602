find_package(Qt5 REQUIRED COMPONENTS Widgets)

# Everything but main() is a library: the app's Qt tests drive the same main window.
add_library(isrViewerApp STATIC
  isrExportDialog.cxx
  isrHeadless.cxx
  isrHeadlessCompare.cxx
  isrClipPanel.cxx
  isrHelp.cxx
  isrHistoryPanel.cxx
  isrMainWindow.cxx
  isrMainWindowExport.cxx
  isrMainWindowPanels.cxx
  isrMainWindowProbe.cxx
  isrMainWindowReload.cxx
  isrQuantitiesPanel.cxx
  isrRangeSlider.cxx
  isrSettingsDialog.cxx
  isrTimePlot.cxx
  isrTouchNavigation.cxx)
set_target_properties(isrViewerApp PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(isrViewerApp PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(isrViewerApp PRIVATE ISR_VERSION="${PROJECT_VERSION}"
  ISR_DOCUMENTATION_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(isrViewerApp PUBLIC
  ISR::Analysis
  ISR::Core
  ISR::Export
  ISR::Passes
  ISR::Reader
  ISR::View
  Qt5::Widgets
  VTK::ChartsCore
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonSystem
  VTK::GUISupportQt
  VTK::IOImage
  VTK::InteractionStyle
  VTK::InteractionWidgets
  VTK::RenderingAnnotation
  VTK::RenderingContextOpenGL2
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
  VTK::ViewsContext2D)

add_executable(isr-viewer main.cxx)
target_link_libraries(isr-viewer PRIVATE isrViewerApp)
vtk_module_autoinit(TARGETS isr-viewer isrViewerApp
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType VTK::GUISupportQt
    VTK::RenderingContextOpenGL2)
install(TARGETS isr-viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
