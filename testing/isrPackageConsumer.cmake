# A VTK developer's use of the library, from outside the tree: installs the build into a new prefix,
# then configures, builds and runs examples/passes as a separate project that finds the library
# with find_package(ISRViewer) on that prefix alone, and checks that what it runs with is the
# prefix's libraries (nothing of the build tree); then the same against the build tree.
#   cmake -DBUILD_DIR=build -DEXAMPLE_DIR=examples/passes -DWORK_DIR=dir
#         [-DPVPYTHON=pvpython -DPVBATCH=pvbatch -DPYTHON_PACKAGE_DIR=lib/python3.X/dist-packages]
#         -P isrPackageConsumer.cmake
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

# Configures and builds the example in BINARY with PACKAGE_ROOT as its only CMAKE_PREFIX_PATH, and
# checks that the ISRViewer package it found is PACKAGE_ROOT's (the build tree has one too).
function(build_example binary package_root)
  run("configuring the example against ${package_root}" "${CMAKE_COMMAND}" -S "${EXAMPLE_DIR}"
    -B "${binary}" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${package_root}")
  file(STRINGS "${binary}/CMakeCache.txt" found REGEX "^ISRViewer_DIR:")
  if(NOT found STREQUAL "ISRViewer_DIR:PATH=${package_root}/lib/cmake/ISRViewer")
    message(FATAL_ERROR "against ${package_root}, the example found another package: ${found}")
  endif()
  run("building the example against ${package_root}" "${CMAKE_COMMAND}" --build "${binary}" -j2)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run("installing the build" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
if(NOT EXISTS "${prefix}/lib/cmake/ISRViewer/ISRViewerConfig.cmake")
  message(FATAL_ERROR "the install has no lib/cmake/ISRViewer/ISRViewerConfig.cmake")
endif()
build_example("${WORK_DIR}/build" "${prefix}")

# A scene from the installed isr, and one of its meshes rendered with the passes.
run("writing a demo scene with the installed isr" "${prefix}/bin/isr" demo --timesteps 1 "${WORK_DIR}/demo")
set(mesh "${WORK_DIR}/demo/full/stent/stent_0000.bin")
run("running the example" "${WORK_DIR}/build/isrPassesExample" "${mesh}" "${WORK_DIR}/picture.png")
file(SIZE "${WORK_DIR}/picture.png" bytes)
# 800x600: a blank picture compresses to a few kilobytes, the model with its shadows to many more.
if(bytes LESS 20000)
  message(FATAL_ERROR "the example's picture has ${bytes} bytes: nothing rendered?")
endif()

# The example's regression-image test, built against the prefix, against its baseline.
set(baseline "${EXAMPLE_DIR}/Baseline/TestPassesImage.png")
if(NOT EXISTS "${baseline}")
  message(FATAL_ERROR "no baseline ${baseline}")
endif()
run("the example's regression-image test" "${WORK_DIR}/build/TestPassesImage" -V "${baseline}" -T "${WORK_DIR}")

# The ISR libraries it ran with are the prefix's.
run("listing the example's libraries" ldd "${WORK_DIR}/build/isrPassesExample")
string(REGEX MATCHALL "libvtkISR[A-Za-z]+[^ ]* => [^ ]+" isr_libraries "${run_output}")
list(LENGTH isr_libraries count)
if(count LESS 3)
  message(FATAL_ERROR "the example links fewer ISR libraries than expected:\n${run_output}")
endif()
foreach(library IN LISTS isr_libraries)
  if(NOT library MATCHES " => ${prefix}/")
    message(FATAL_ERROR "not from the prefix: ${library}")
  endif()
endforeach()
# With the ParaView plugin, the Python package: importable from the prefix alone, in pvpython
# and in pvbatch.
if(PVPYTHON AND PYTHON_PACKAGE_DIR)
  set(package "${prefix}/${PYTHON_PACKAGE_DIR}")
  if(NOT EXISTS "${package}/isr/__init__.py")
    message(FATAL_ERROR "the install has no Python package ${package}/isr")
  endif()
  file(WRITE "${WORK_DIR}/import_isr.py" "import sys\nimport isr\np = isr.vtkISRSSAOPass()\nr = isr.vtkISRSceneReader()\nsys.exit(0 if isr.__file__.startswith('${prefix}/') else 1)\n")
  run("importing the installed Python package in pvpython" env "PYTHONPATH=${package}" "${PVPYTHON}" --dr
    "${WORK_DIR}/import_isr.py")
  if(PVBATCH)
    run("importing the installed Python package in pvbatch" env "PYTHONPATH=${package}"
      OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "${PVBATCH}" --dr "${WORK_DIR}/import_isr.py")
  endif()
endif()

# The build tree is a package too: the example configured and built against it.
build_example("${WORK_DIR}/build-from-tree" "${BUILD_DIR}")
run("running the example built against the build tree" "${WORK_DIR}/build-from-tree/isrPassesExample" "${mesh}"
  "${WORK_DIR}/picture-from-tree.png")
message(STATUS "the example rendered ${mesh} (${bytes} bytes) with ${count} ISR libraries from ${prefix}")
