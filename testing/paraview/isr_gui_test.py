"""The ISR plugin in the ParaView GUI, run by ctest: paraview --dr --script=THIS.

The GUI's Python shell runs the script at start-up (this ParaView build does not run Python test
scripts given with --test-script) and passes it no arguments: ISR_TEST_PLUGIN, ISR_TEST_ISR,
ISR_TEST_WORKDIR, ISR_TEST_BASELINES and ISR_TEST_SCRIPTS (this folder: __file__ is not set in
the GUI's shell), set by ctest, say where things are. The scene is opened the way File > Open
does (the reader factory picks the reader by extension), shown in an ISR View in the GUI's
layout (a Qt render widget), and the screenshot must match the pvpython baseline; a screenshot
at twice the view's size (tiles) must match one of a view of that size.
"""
import os
import subprocess
import sys
import traceback

from paraview.simple import *


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def main():
    sys.path.insert(0, os.environ["ISR_TEST_SCRIPTS"])
    from isr_images import difference
    PLUGIN, ISR = os.environ["ISR_TEST_PLUGIN"], os.environ["ISR_TEST_ISR"]
    WORKDIR, BASELINES = os.environ["ISR_TEST_WORKDIR"], os.environ["ISR_TEST_BASELINES"]
    LoadPlugin(PLUGIN, remote=False, ns=globals())
    folder = os.path.join(WORKDIR, "demo-gui")
    subprocess.run([ISR, "demo", folder, "--size", "small", "--timesteps", "4", "--force"], check=True,
                   stdout=subprocess.DEVNULL)
    scene = os.path.join(folder, "scene.isr")

    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    check(factory.CanReadFile(scene, servermanager.ActiveConnection.Session), "no reader for %s" % scene)
    check(factory.GetReaderName() == "ISRSceneReader", "File > Open would use %s" % factory.GetReaderName())
    reader = OpenDataFile(scene)
    check(reader is not None and reader.GetXMLName() == "ISRSceneReader", "OpenDataFile gave %s" % reader)
    reader.Variant = "clipped"
    animation = GetAnimationScene()
    animation.UpdateAnimationUsingDataTimeSteps()
    animation.AnimationTime = reader.TimestepValues[-1]

    view = CreateView("ISRView")
    AssignViewToLayout(view=view, layout=GetLayout())
    view.ViewSize = [480, 270]
    view.Background = [1.0, 1.0, 1.0]
    view.UseColorPaletteForBackground = 0
    view.OrientationAxesVisibility = 0
    display = Show(reader, view)
    display.ColorArrayName = ["POINTS", ""]
    display.DiffuseColor = [0.85, 0.55, 0.5]
    view.AmbientOcclusionSSAO = 1
    view.ShadowCube = 1
    Render(view)  # the session's first Render resets the camera; the fixed one comes after
    view.CameraPosition = [5.0, -17.0, 10.5]
    view.CameraFocalPoint = [0.0, 0.0, 8.0]
    view.CameraViewUp = [1.0, 0.0, 0.0]
    view.CameraViewAngle = 30.0
    shot = os.path.join(WORKDIR, "paraview_gui_both.png")
    SaveScreenshot(shot, view, ImageResolution=[480, 270], TransparentBackground=0)

    mean, fraction = difference(shot, os.path.join(BASELINES, "paraview_both.png"))
    # The GUI takes print() for its output window: the log goes to the process's own stdout.
    sys.__stdout__.write("paraview_gui_both: mean %.3f, above 24: %.4f\n" % (mean, fraction))
    # The pvpython baseline's threshold (the same passes and camera; only the GUI's window differs).
    check(mean <= 1.5 and fraction <= 0.005, "the GUI's ISR View differs from the baseline: mean %.3f, %.4f above 24" % (mean, fraction))
    # File > Save Screenshot at twice the view's size (rendered in 2 x 2 tiles) against a view of
    # that size: no tile borders (isr_plugin_tiles.py, the same check in pvpython).
    from isr_plugin_tiles import seams_and_elsewhere
    shots = {}
    for name, size in (("whole", [960, 540]), ("2x2", [480, 270])):
        view.ViewSize = size
        Render(view)
        shots[name] = os.path.join(WORKDIR, "paraview_gui_tiles_%s.png" % name)
        SaveScreenshot(shots[name], view, ImageResolution=[960, 540], TransparentBackground=0)
    seams, elsewhere = seams_and_elsewhere(shots["2x2"], shots["whole"], (480, 270))
    sys.__stdout__.write("gui tiles: %.3f at the tile borders, %.3f elsewhere\n" % (seams, elsewhere))
    check(elsewhere < 1.0 and seams < 0.5 + 1.5 * elsewhere,
          "the GUI's tiled screenshot: %.3f at the tile borders, %.3f elsewhere" % (seams, elsewhere))
    sys.__stdout__.write("gui: ok\n")


# The GUI keeps running after a script: the exit code is the result (a traceback on failure).
try:
    main()
    sys.__stdout__.flush()
    os._exit(0)
except BaseException:
    traceback.print_exc(file=sys.__stderr__)
    sys.__stderr__.flush()
    os._exit(1)
