"""The ISR View's clip planes, a case of isr_plugin_test.py (which passes itself as `t`: its
helpers, work folder and baselines)."""
import os

from paraview.simple import GetAnimationScene, Render, SaveScreenshot

from isr_images import difference


def case_clip(t):
    """ISR View > Clip Planes: the near half of the full vessel cut away by a plane through its
    axis shows the inside as the precomputed clipped variant does (less its built-in cut faces);
    a moved plane moves the cut, a plane that misses changes nothing, a zero normal is refused and
    left out, no planes give the uncut picture again."""
    scene, document = t.demo_scene()
    reader = t.open_scene(scene)
    reader.Variant = "full"
    last = document["timesteps"][-1]["time"]
    reader.UpdatePipeline(last)
    animation = GetAnimationScene()
    animation.UpdateAnimationUsingDataTimeSteps()
    animation.AnimationTime = last
    view = t.isr_view(reader, False, False)

    def shot(name):
        Render(view)
        t.fixed_camera(view)
        path = os.path.join(t.WORKDIR, name + ".png")
        SaveScreenshot(path, view, ImageResolution=[480, 270], TransparentBackground=0)
        return path

    whole = shot("clip-whole")
    view.ClipPlanes = [0, 0, 8, 0, 1, 0]  # keeps y >= 0: the half away from the camera
    cut = t.expect_baseline(view, "paraview_clip")
    mean, fraction = difference(cut, whole)
    t.check(fraction > 0.05, "the plane cuts nothing away (%.4f of the pixels differ)" % fraction)
    reader.Variant = "clipped"  # the same cut, precomputed, with its cut faces
    reader.UpdatePipeline(last)
    view.ClipPlanes = []
    precomputed = shot("clip-precomputed")
    mean, fraction = difference(cut, precomputed)
    print("clip against the clipped variant: mean %.3f, above 24: %.4f" % (mean, fraction))
    # They differ where the variant has cut faces and the open cut shows the wall's inside: the
    # bands above and below the lumen (14 % of the picture when this was written); a cut in the
    # wrong place or none differs in over a third.
    t.check(fraction < 0.2, "the cut differs from the clipped variant in %.4f of the pixels" % fraction)
    reader.Variant = "full"
    reader.UpdatePipeline(last)
    view.ClipPlanes = [0, 0.8, 8, 0, 1, 0]
    moved = shot("clip-moved")
    t.check(difference(moved, cut)[1] > 0.005, "moving the plane changes nothing")
    view.ClipPlanes = [0, -50, 8, 0, 1, 0]  # every point of the vessel is on its kept side
    missed = shot("clip-missed")
    mean, fraction = difference(missed, whole)
    t.check(mean < 0.05 and fraction == 0, "a plane that misses changes the picture (mean %.3f)" % mean)
    view.ClipPlanes = [0, 0, 8, 0, 0, 0]
    refused = shot("clip-refused")
    t.check(difference(refused, whole)[1] == 0, "a zero normal clips")
    view.ClipPlanes = []
    again = shot("clip-none")
    t.check(difference(again, whole)[1] == 0, "without planes the picture is not the uncut one")
    print("clip: ok")
