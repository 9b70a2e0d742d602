# ISRViewerConfig.cmake and ISRViewerConfigVersion.cmake, for the build tree (build/lib/cmake/
# ISRViewer, beside the targets VTK's module system exports there) and the install tree.
include(CMakePackageConfigHelpers)

# The VTK modules the ISR modules depend on, publicly or privately (a consumer links the shared
# libraries, whose imported targets name them), from their vtk.module files.
set(ISR_PACKAGE_VTK_COMPONENTS)
foreach(module_file IN ITEMS vtkISR reader passes view export)
  file(STRINGS "${PROJECT_SOURCE_DIR}/${module_file}/vtk.module" lines REGEX "^ +VTK::")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    string(REPLACE "VTK::" "" component "${line}")
    list(APPEND ISR_PACKAGE_VTK_COMPONENTS "${component}")
  endforeach()
endforeach()
list(REMOVE_DUPLICATES ISR_PACKAGE_VTK_COMPONENTS)
list(SORT ISR_PACKAGE_VTK_COMPONENTS)
list(JOIN ISR_PACKAGE_VTK_COMPONENTS " " ISR_PACKAGE_VTK_COMPONENTS)

configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/ISRViewerConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${isr_package_destination}/ISRViewerConfig.cmake"
  INSTALL_DESTINATION "${isr_package_destination}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${isr_package_destination}/ISRViewerConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES "${CMAKE_BINARY_DIR}/${isr_package_destination}/ISRViewerConfig.cmake"
        "${CMAKE_BINARY_DIR}/${isr_package_destination}/ISRViewerConfigVersion.cmake"
  DESTINATION "${isr_package_destination}")
