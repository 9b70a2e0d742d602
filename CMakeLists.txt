cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView's package configuration looks for MPI C and HDF5.
project(ISRViewer VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

option(ISR_BUILD_TESTING "Build the tests" ON)
option(ISR_SANITIZE_ADDRESS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ISR_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(ISR_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(ISR_SANITIZE_ADDRESS AND ISR_SANITIZE_THREAD)
  message(FATAL_ERROR "ISR_SANITIZE_ADDRESS and ISR_SANITIZE_THREAD exclude each other")
endif()
if(ISR_SANITIZE_ADDRESS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ISR_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(ISR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ISR_BUILD_FUZZERS needs clang (CC=clang CXX=clang++)")
  endif()
  # Everything the fuzzers link is instrumented too.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
include(GNUInstallDirs)
# Relative, so an installed tree works wherever it is put: bin/ and lib/ find lib/, and the
# ParaView plugin in lib/paraview-5.11/plugins/ISRViewer/ finds lib/ three levels up.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../..")

# VTK comes from Debian's ParaView 5.11 (never libvtk9-dev, which conflicts with paraview-dev).
find_package(ParaView REQUIRED)
find_package(VTK REQUIRED COMPONENTS
  ChartsCore
  CommonCore
  CommonDataModel
  CommonExecutionModel
  CommonSystem
  CommonTransforms
  FiltersCore
  FiltersGeneral
  FiltersGeometry
  FiltersModeling
  FiltersSources
  GUISupportQt
  IOFFMPEG
  IOGeometry
  IOImage
  IOLegacy
  IOMovie
  IOOggTheora
  IOPLY
  IOXML
  IOXMLParser
  ImagingCore
  ImagingHybrid
  InteractionStyle
  InteractionWidgets
  RenderingAnnotation
  RenderingContextOpenGL2
  RenderingCore
  RenderingFreeType
  RenderingOpenGL2
  TestingRendering
  ViewsContext2D
  cli11
  opengl)

# Shared, like VTK's own modules: the app, the tools and the ParaView plugin then share one copy of
# the process-wide state (zero-copy registry, buffer pool).
set(BUILD_SHARED_LIBS ON)

vtk_module_scan(
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/vtkISR/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/reader/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/passes/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/view/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/export/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/analysis/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/filters/vtk.module"
  REQUEST_MODULES ISR::Core ISR::Reader ISR::Passes ISR::View ISR::Export ISR::Analysis ISR::Filters
  PROVIDES_MODULES isr_modules
  ENABLE_TESTS OFF)

# The modules' CMake package (find_package(ISRViewer), in the build tree and the install tree):
# VTK's module system writes the targets (ISR::Core, ...) and their module properties; the
# configuration and version files below find their VTK for the consumer.
set(isr_package_destination "${CMAKE_INSTALL_LIBDIR}/cmake/ISRViewer")
vtk_module_build(
  MODULES ${isr_modules}
  INSTALL_HEADERS ON
  INSTALL_EXPORT ISR
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/isr"
  CMAKE_DESTINATION "${isr_package_destination}"
  PACKAGE ISR
  VERSION "${PROJECT_VERSION}"
  SOVERSION 1)
include(cmake/isrPackage.cmake)

# The ParaView plugin. Not in sanitizer or fuzzer builds: pvpython and pvbatch are not
# instrumented, and an instrumented plugin cannot load into them.
option(ISR_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (plugin/)" ON)
if(ISR_BUILD_PARAVIEW_PLUGIN AND (ISR_SANITIZE_ADDRESS OR ISR_SANITIZE_THREAD OR ISR_BUILD_FUZZERS))
  set(ISR_BUILD_PARAVIEW_PLUGIN OFF)
endif()
if(ISR_BUILD_PARAVIEW_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
    PROVIDES_PLUGINS isr_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  # build/lib/paraview-5.11/plugins/ISRViewer/ISRViewer.so, installed under the same path.
  paraview_plugin_build(
    PLUGINS ${isr_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
    PLUGINS_FILE_NAME "isr.plugins.xml"
    TARGET isr_paraview_plugins
    ADD_INSTALL_RPATHS ON)
  include(cmake/isrPython.cmake)
endif()

add_subdirectory(tools)
add_subdirectory(app)
# Built with the project so that they never rot; also built on their own against an install
# (testing/isrPackageConsumer.cmake).
add_subdirectory(examples/passes)
if(ISR_BUILD_FUZZERS)
  add_subdirectory(testing/fuzz)
endif()

if(ISR_BUILD_TESTING)
  enable_testing()
  add_subdirectory(testing)
endif()
