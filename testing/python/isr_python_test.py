# The ISR modules from Python (pvpython): the passes composed as vtkISRRenderSteps does, on the
# scene of examples/passes/TestPassesImage.cxx, give that test's baseline picture (vtkTesting,
# threshold 0.05), and the readers read a scene.
#   pvpython isr_python_test.py BASELINE.png TEMPDIR SCENE.isr   (PYTHONPATH: the isr package)
import os
import sys

from isr import vtkISRSceneReader, vtkISRShadowCubePass, vtkISRSSAOPass
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkParametricFunctionSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow
from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass
from vtkmodules.vtkTestingRendering import vtkTesting

baseline, temporary, scene_file = (os.path.abspath(a) for a in sys.argv[1:4])

torus = vtkParametricTorus()
torus.SetRingRadius(1.0)
torus.SetCrossSectionRadius(0.35)
ring = vtkParametricFunctionSource()
ring.SetParametricFunction(torus)
ring.SetUResolution(96)
ring.SetVResolution(48)
plate = vtkCubeSource()
plate.SetBounds(-1.8, 1.8, -1.8, 1.8, -0.55, -0.35)

renderer = vtkRenderer()
renderer.SetBackground(1, 1, 1)
for source, color in ((ring, (0.85, 0.45, 0.45)), (plate, (0.8, 0.8, 0.8))):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color)
    renderer.AddActor(actor)

bounds = (-1.8, 1.8, -1.8, 1.8, -0.55, 0.35)
ssao = vtkISRSSAOPass()
ssao.SetBounds(bounds)
shadows = vtkISRShadowCubePass()
shadows.SetBounds(bounds)
# VTK's render steps, the opaque step wrapped by the shadow cube and that by the occlusion.
steps = vtkRenderStepsPass()
shadows.SetDelegatePass(steps.GetOpaquePass())
ssao.SetDelegatePass(shadows)
steps.SetOpaquePass(ssao)
renderer.SetPass(steps)

window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetMultiSamples(0)
window.SetSize(400, 300)
window.AddRenderer(renderer)
camera = renderer.GetActiveCamera()
camera.SetPosition(4, -6, 5)
camera.SetFocalPoint(0, 0, -0.2)
camera.SetViewUp(0, 0, 1)
renderer.ResetCamera()
window.Render()

testing = vtkTesting()
for argument in ("-V", baseline, "-T", temporary):
    testing.AddArgument(argument)
testing.SetRenderWindow(window)
if testing.RegressionTest(0.05) != vtkTesting.PASSED:
    sys.exit("the picture from Python differs from %s (error %g)" % (baseline, testing.GetImageDifference()))

reader = vtkISRSceneReader()
reader.SetFileName(scene_file)
reader.Update()
if reader.GetOutput().GetNumberOfPartitionedDataSets() == 0:
    sys.exit("vtkISRSceneReader read no element of %s" % scene_file)
print("python: the passes' picture matches %s; %s has %d elements" % (
    baseline, scene_file, reader.GetOutput().GetNumberOfPartitionedDataSets()))
