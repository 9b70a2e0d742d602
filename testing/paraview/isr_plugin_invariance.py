"""The ISR View's pictures of one model scaled and moved far from the origin, a case of
isr_plugin_test.py (which passes itself as `t`: its helpers and work folder)."""
import os
import subprocess

from paraview.simple import Delete, Render, SaveScreenshot


def look_at_bounds(view, bounds):
    """The same view of any placement: a fixed direction, a fixed multiple of the diagonal."""
    b = bounds
    diagonal = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
    centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    direction = [-0.55, -0.75, -0.45]
    n = sum(c * c for c in direction) ** 0.5
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[i] - 2.6 * diagonal * direction[i] / n for i in range(3)]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    view.OrientationAxesVisibility = 0


def case_invariance(t):
    """The ISR View with SSAO and the shadow cube on the same model scaled and moved far from the
    origin (a .vtp from another tool through isr convert): the same picture, a one-pixel shift
    allowed (isr_images.shift_tolerant_difference), within mean 0.5 and 0.25 % of the pixels;
    also cut by a plane through the sphere, whose cut face the caps fill."""
    from isr_shapes import OFFSET_DIRECTION, sphere_on_slab_with_post, write_placed
    from isr_images import shift_tolerant_difference
    model = sphere_on_slab_with_post()
    shots, cuts = [], []
    for k, (scale, offset) in enumerate([(1.0, 0.0), (1e-3, 3000.0), (1e3, 1e4), (1e-4, 0.0)]):
        vtp = os.path.join(t.WORKDIR, "placed%d.vtp" % k)
        write_placed(model, scale, offset, vtp)
        out = os.path.join(t.WORKDIR, "placed%d" % k)
        subprocess.run([t.ISR, "convert", vtp, "-o", out, "--element", "model"], check=True, stdout=subprocess.DEVNULL)
        reader = t.open_scene(os.path.join(out, "scene.isr"))
        view = t.isr_view(reader, True, True)
        view.Background = [0.32, 0.34, 0.43]
        reader.UpdatePipeline()
        look_at_bounds(view, reader.GetDataInformation().GetBounds())
        Render(view)
        look_at_bounds(view, reader.GetDataInformation().GetBounds())
        shot = os.path.join(t.WORKDIR, "invariance%d.png" % k)
        SaveScreenshot(shot, view, ImageResolution=[480, 270], TransparentBackground=0)
        shots.append((scale, offset, shot))
        # The sphere's centre, placed as the model is (isr_shapes.write_placed).
        b = model.GetBounds()
        diagonal = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
        centre = [scale * c + offset * scale * diagonal * d for c, d in zip((-0.1, -0.1, 0.6), OFFSET_DIRECTION)]
        view.ClipPlanes = centre + [-0.35, -0.9, -0.25]  # keeps the far side: the cut faces the camera
        cut = os.path.join(t.WORKDIR, "invariance-cut%d.png" % k)
        SaveScreenshot(cut, view, ImageResolution=[480, 270], TransparentBackground=0)
        cuts.append((scale, offset, cut))
        if k == 0:
            view.ClipCaps = 0
            open_cut = os.path.join(t.WORKDIR, "invariance-open.png")
            SaveScreenshot(open_cut, view, ImageResolution=[480, 270], TransparentBackground=0)
        Delete(view)
        Delete(reader)
    mean, fraction = shift_tolerant_difference(cuts[0][2], shots[0][2])
    t.check(fraction > 0.01, "the plane cuts nothing away (%.4f of the pixels differ)" % fraction)
    mean, fraction = shift_tolerant_difference(cuts[0][2], open_cut)
    t.check(fraction > 0.01, "the caps fill nothing (%.4f of the pixels differ from the open cut)" % fraction)
    for scale, offset, shot in shots[1:] + cuts[1:]:
        reference = (shots if shot in [s[2] for s in shots] else cuts)[0][2]
        mean, fraction = shift_tolerant_difference(shot, reference)
        print("%s: scale %g, %g diagonals away: mean %.3f, above 24: %.4f" % (os.path.basename(shot), scale, offset,
                                                                             mean, fraction))
        t.check(mean <= 0.5 and fraction <= 0.0025,
                "scale %g, %g diagonals away differs from scale 1 at the origin: mean %.3f, %.4f of the pixels"
                % (scale, offset, mean, fraction))
    print("invariance: ok")
