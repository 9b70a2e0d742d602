# The VTK modules wrapped for Python, against ParaView's VTK, in the package `isr` beside
# ParaView's `vtkmodules`: `from isr import vtkISRSSAOPass, vtkISRSceneReader` in pvpython and
# pvbatch. Built into build/lib/python3.X/dist-packages/isr and installed under the prefix's
# lib/python3.X/dist-packages (on Debian's path for /usr/local).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(isr_python_destination
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
vtk_module_wrap_python(
  MODULES ${isr_modules}
  TARGET ISR::PythonModules
  WRAPPED_MODULES isr_python_modules
  PYTHON_PACKAGE "isr"
  MODULE_DESTINATION "${isr_python_destination}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION "${isr_package_destination}"
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF
  INTERPRETER DISABLE)
# The package's __init__ gathers the modules' classes under `isr`.
configure_file("${PROJECT_SOURCE_DIR}/python/isr/__init__.py"
  "${CMAKE_BINARY_DIR}/${isr_python_destination}/isr/__init__.py" COPYONLY)
install(FILES "${CMAKE_BINARY_DIR}/${isr_python_destination}/isr/__init__.py"
  DESTINATION "${isr_python_destination}/isr")
set(ISR_PYTHON_PATH "${CMAKE_BINARY_DIR}/${isr_python_destination}" CACHE INTERNAL "")
