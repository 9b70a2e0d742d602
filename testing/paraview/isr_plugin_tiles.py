"""The ISR View's screenshots larger than the view, a case of isr_plugin_test.py (which passes
itself as `t`: its helpers, work folder and baselines)."""
import os

from paraview.simple import Render, SaveScreenshot

from isr_images import rgb_pair


def seams_and_elsewhere(actual_path, expected_path, tile):
    """Mean absolute difference per channel (0..255) within 2 pixels of the tile borders (at
    multiples of `tile`, width and height) and over the other pixels."""
    import numpy

    a, b = rgb_pair(actual_path, expected_path)
    d = numpy.abs(a - b).mean(axis=2)
    near = numpy.zeros(d.shape, dtype=bool)
    for border in range(tile[0], d.shape[1], tile[0]):
        near[:, border - 2:border + 2] = True
    for border in range(tile[1], d.shape[0], tile[1]):
        near[border - 2:border + 2, :] = True
    return float(d[near].mean()), float(d[~near].mean())


def case_tiles(t):
    """SaveScreenshot at twice the view's size (ParaView renders it in 2 x 2 tiles) gives the
    picture of a view of that size: SSAO and the shadow cube show no tile borders, on the
    clipped demo with SSAO and the shadow cube."""
    scene, document = t.demo_scene()
    reader = t.open_scene(scene)
    reader.Variant = "clipped"
    last = document["timesteps"][-1]["time"]
    reader.UpdatePipeline(last)
    view = t.isr_view(reader, True, True)
    view.ViewTime = last

    def shot(name, view_size):
        view.ViewSize = view_size
        Render(view)  # the first render resets the camera
        t.fixed_camera(view)
        path = os.path.join(t.WORKDIR, name + ".png")
        SaveScreenshot(path, view, ImageResolution=[800, 540], TransparentBackground=0)
        return path

    whole = shot("tiles-whole", [800, 540])
    tiled = shot("tiles-2x2", [400, 270])
    seams, elsewhere = seams_and_elsewhere(tiled, whole, (400, 270))
    print("tiled against whole: %.3f at the tile borders, %.3f elsewhere" % (seams, elsewhere))
    t.check(elsewhere < 1.0, "the tiled screenshot differs from the whole one: mean %.3f" % elsewhere)
    t.check(seams < 0.5 + 1.5 * elsewhere,
            "the tile borders show in the tiled screenshot: %.3f there, %.3f elsewhere" % (seams, elsewhere))
