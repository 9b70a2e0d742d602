# An ISR scene in ParaView's ISR View with SSAO and the shadow cube, coloured by an attribute, saved
# as a picture: the plugin from pvpython (or pvbatch).
#
#   pvpython examples/paraview/isr_view_screenshot.py PLUGIN.so SCENE.isr OUT.png [ATTRIBUTE]
# PLUGIN.so: build/lib/paraview-5.11/plugins/ISRViewer/ISRViewer.so, or its installed copy.
import sys

from paraview.simple import ColorBy, CreateView, GetAnimationScene, LoadPlugin, SaveScreenshot, Show

if len(sys.argv) not in (4, 5):
    sys.exit("usage: isr_view_screenshot.py PLUGIN.so SCENE.isr OUT.png [ATTRIBUTE]")
plugin, scene_file, picture = sys.argv[1:4]
attribute = sys.argv[4] if len(sys.argv) == 5 else None

LoadPlugin(plugin, remote=False, ns=globals())
scene = ISRSceneReader(FileName=scene_file)  # noqa: F821 (defined by the plugin)
view = CreateView("ISRView")
# Rendered at the picture's size: a picture larger than the view is rendered in tiles, and SSAO
# computed tile by tile shows the tiles' borders.
view.ViewSize = [800, 600]
view.AmbientOcclusionSSAO = 1
view.ShadowCube = 1
view.CenterAxesVisibility = 0  # a figure without the rotation centre's cross
view.OrientationAxesVisibility = 0
display = Show(scene, view)
if attribute:
    ColorBy(display, ("POINTS", attribute))
    display.SetScalarBarVisibility(view, True)
GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
camera = view.GetActiveCamera()  # an oblique view: the shadows fall on three walls
camera.Azimuth(35)
camera.Elevation(25)
view.ResetCamera()
SaveScreenshot(picture, view, ImageResolution=[800, 600])
print("wrote", picture)
