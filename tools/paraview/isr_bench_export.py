"""`isr bench export`: exporting an animation, isr-viewer against ParaView's SaveAnimation.

Run by `isr bench export` as:
    pvpython isr_bench_export.py PLUGIN ISR WORKDIR SIZE REPEATS JSON ISR_VIEWER
The medium demo (20 steps, clipped, the lumen coloured by thickness) is exported at 1280x720 to an
AVI by both: by `isr-viewer --movie` (its own process: GPU pool, prefetching cache) and by
ParaView's SaveAnimation of the same meshes saved as .pvd series (what a ParaView user has today),
in a pvpython process of its own, both through VTK's vtkFFMPEGWriter. Start-up, reading the scene
and the first frame are not the export's rate: each side also exports one frame, and the rate is
(20 - 1) frames over the difference of the two times. Runs alternate REPEATS times; medians.
"""
import json
import os
import re
import subprocess
import sys
import time

from paraview.simple import *

from isr_bench_common import make_demo_and_pvd, median, reporter, run_player, scene_contents, step_index

PLAYER_MARK = "isr-bench-export:"
SIZE = [1280, 720]
RATE = 10


def paraview_player(plugin, workdir):
    """ParaView's SaveAnimation of the .pvd series: seconds for all frames and for one frame."""
    elements, steps = scene_contents(os.path.join(workdir, "demo", "scene.isr"))
    view = CreateView("RenderView")
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    for element in elements:
        reader = PVDReader(FileName=os.path.join(workdir, "pvd", element + ".pvd"))
        display = Show(reader, view)
        if element == "lumen":
            ColorBy(display, ("POINTS", "thickness"))
            display.SetScalarBarVisibility(view, True)
    animation = GetAnimationScene()
    animation.UpdateAnimationUsingDataTimeSteps()
    Render(view)
    view.ResetCamera()
    result = {}
    for name, window in (("all", [0, len(steps) - 1]), ("one", [0, 0])):
        path = os.path.join(workdir, "paraview-%s.avi" % name)
        start = time.perf_counter()
        SaveAnimation(path, view, ImageResolution=SIZE, FrameRate=RATE, FrameWindow=window)
        result[name] = time.perf_counter() - start
    print(PLAYER_MARK + json.dumps(result), flush=True)


def isr_viewer_seconds(viewer, workdir, timesteps):
    command = [viewer, os.path.join(workdir, "demo", "scene.isr"), "--variant", "clipped", "--attribute",
               "thickness", "--size", "%dx%d" % tuple(SIZE), "--fps", str(RATE), "--timesteps", timesteps,
               "--movie", os.path.join(workdir, "isr.avi")]
    start = time.perf_counter()
    run = subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         universal_newlines=True)
    seconds = time.perf_counter() - start
    # isr-viewer's own account of the export: "... render R ms, read-back B ms, write W ms a frame"
    stages = {}
    for line in run.stderr.splitlines():
        match = re.search(r"render ([0-9.]+) ms, read-back ([0-9.]+) ms, write ([0-9.]+) ms a frame", line)
        if match:
            stages = {"render": float(match.group(1)), "readback": float(match.group(2)),
                      "write": float(match.group(3))}
    return seconds, stages


def run_paraview(plugin, workdir):
    return run_player(os.path.abspath(__file__), PLAYER_MARK, [plugin, workdir])


def driver(plugin, isr, workdir, size, repeats, as_json, viewer):
    report = reporter("export", as_json)
    # The clipped variant's meshes and attributes, and the same as .vtp series, one .pvd per element.
    scene_path = make_demo_and_pvd(plugin, isr, workdir, size, variant="clipped")
    elements, steps = scene_contents(scene_path)
    first = str(step_index(steps[0], 0))
    frames = len(steps)
    ours, theirs, stages = [], [], {"render": [], "readback": [], "write": []}
    for repeat in range(repeats):
        all_steps, spent = isr_viewer_seconds(viewer, workdir, ":")
        one_step, _ = isr_viewer_seconds(viewer, workdir, first + ":" + first)
        ours.append((frames - 1) / max(all_steps - one_step, 1e-6))
        for key in stages:
            stages[key].append(spent[key])
        paraview = run_paraview(plugin, workdir)
        theirs.append((frames - 1) / max(paraview["all"] - paraview["one"], 1e-6))
    fps, fps_paraview = median(ours), median(theirs)
    report("fps", fps, "frames/s")
    report("fps_paraview", fps_paraview, "frames/s")
    report("speedup_vs_paraview", fps / fps_paraview, "x")
    # What a frame costs each: ours is a render of the step (its upload included), the read-back
    # and the encoding; it cannot fall below the renderer's own frame time for this view.
    report("frame_ms", 1000.0 / fps, "ms")
    report("frame_ms_paraview", 1000.0 / fps_paraview, "ms")
    report("stage_ms_render", median(stages["render"]), "ms")
    report("stage_ms_readback", median(stages["readback"]), "ms")
    report("stage_ms_write", median(stages["write"]), "ms")
    # Even an exporter that cost nothing but its renders could not pass this on this machine.
    report("speedup_bound_by_render", (1000.0 / fps_paraview) / median(stages["render"]), "x")


if sys.argv[1] == "--player":
    paraview_player(*sys.argv[2:4])
else:
    PLUGIN, ISR, WORKDIR, SIZE_NAME, REPEATS, AS_JSON, VIEWER = sys.argv[1:8]
    driver(PLUGIN, ISR, WORKDIR, SIZE_NAME, int(REPEATS), AS_JSON == "1", VIEWER)
