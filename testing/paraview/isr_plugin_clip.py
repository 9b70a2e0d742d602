"""The ISR View's clip planes, a case of isr_plugin_test.py (which passes itself as `t`: its
helpers, work folder and baselines)."""
import os

from paraview.simple import GetAnimationScene, Render, SaveScreenshot

from isr_images import difference


def case_clip(t):
    """ISR View > Clip Planes: the near half of the full vessel cut away by a plane through its
    axis shows the inside as the precomputed clipped variant does, its cut faces filled by the
    caps (Clip Caps, on by default; off, the cut is open); Unclipped Elements keeps elements whole;
    a moved plane moves the cut, a plane
    that misses changes nothing, a zero normal is refused and left out, no planes give the uncut
    picture again."""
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
    view.ClipCaps = 0
    open_cut = shot("clip-open")
    view.ClipCaps = 1
    # Unclipped Elements: the stent kept whole shows its struts in front of the cut; every element
    # whole is the uncut picture; a name no element has changes nothing (and is reported).
    view.UnclippedElements = ["stent"]
    whole_stent = shot("clip-whole-stent")
    t.check(difference(whole_stent, cut)[1] > 0.005, "the stent kept whole changes nothing")
    view.UnclippedElements = document["element_names"]
    t.check(difference(shot("clip-all-whole"), whole)[0] < 0.05, "every element kept whole is not the uncut picture")
    view.UnclippedElements = ["no-such-element"]
    t.check(difference(shot("clip-unknown"), cut)[1] == 0, "an unknown element name changes the cut")
    view.UnclippedElements = []
    reader.Variant = "clipped"  # the same cut, precomputed, with its cut faces
    reader.UpdatePipeline(last)
    view.ClipPlanes = []
    precomputed = shot("clip-precomputed")
    for name, path, limit in (("capped", cut, 0.01), ("open", open_cut, 0.2)):
        mean, fraction = difference(path, precomputed)
        print("%s cut against the clipped variant: mean %.3f, above 24: %.4f" % (name, mean, fraction))
        # The open cut differs where the variant has cut faces and it shows the wall's inside: the
        # bands above and below the lumen (14 % of the picture when this was written); the caps
        # fill them as the variant's faces do (the struts' sections and the shading of the
        # bands' edges differ a little); a cut in the wrong place or none differs in over a third.
        t.check(fraction < limit, "the %s cut differs from the clipped variant in %.4f of the pixels" % (name, fraction))
    t.check(difference(open_cut, cut)[1] > 0.05, "Clip Caps off changes nothing")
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
