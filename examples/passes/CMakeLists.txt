# A program of your own that uses the ISR render passes: configure it with the ISR Viewer's install
# prefix (or build tree) on CMAKE_PREFIX_PATH, e.g.
#   cmake -S examples/passes -B example-build -DCMAKE_PREFIX_PATH=/opt/isr-viewer
# The ISR Viewer's own build builds it too (the targets are then its own), so it never rots.
cmake_minimum_required(VERSION 3.16)
project(ISRPassesExample LANGUAGES C CXX)

if(NOT TARGET ISR::Passes)
  find_package(ISRViewer 0.1 REQUIRED)
  find_package(VTK REQUIRED COMPONENTS CommonComputationalGeometry FiltersSources IOImage RenderingOpenGL2 TestingRendering)
endif()

add_executable(isrPassesExample isrPassesExample.cxx)
target_compile_features(isrPassesExample PRIVATE cxx_std_17)
target_link_libraries(isrPassesExample PRIVATE ISR::Passes ISR::Reader VTK::IOImage VTK::RenderingOpenGL2)
# Registers the OpenGL implementations of VTK's rendering classes (and the ISR modules' own).
vtk_module_autoinit(TARGETS isrPassesExample MODULES ISR::Passes ISR::Reader VTK::IOImage VTK::RenderingOpenGL2)

# A regression-image test the VTK way: TestPassesImage -V Baseline/TestPassesImage.png.
add_executable(TestPassesImage TestPassesImage.cxx)
target_compile_features(TestPassesImage PRIVATE cxx_std_17)
target_link_libraries(TestPassesImage PRIVATE ISR::Passes VTK::CommonComputationalGeometry VTK::FiltersSources VTK::RenderingOpenGL2 VTK::TestingRendering)
vtk_module_autoinit(TARGETS TestPassesImage MODULES ISR::Passes VTK::RenderingOpenGL2)
