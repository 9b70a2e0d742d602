"""`isr bench paraview`: stepping through time in ParaView, the ISR reader against .pvd/.vtp.

Run by `isr bench paraview` as: pvpython isr_bench_paraview.py PLUGIN ISR WORKDIR SIZE REPEATS JSON
Prints the suite's figures as JSON lines (or a table). Each reader feeds a render view of its
own (1280x720, the same camera); a step is the change of the animation time up to the finished
frame, as when a user plays the series. After one warm-up pass each, the two are played in turn
REPEATS times; the median over all steps is reported.
"""
import json
import os
import subprocess
import sys
import time

from paraview.simple import *

PLUGIN, ISR, WORKDIR, SIZE, REPEATS, AS_JSON = sys.argv[1:7]
REPEATS = int(REPEATS)
AS_JSON = AS_JSON == "1"
LoadPlugin(PLUGIN, remote=False, ns=globals())


def report(metric, value, unit):
    if AS_JSON:
        print(json.dumps({"suite": "paraview", "metric": metric, "value": value, "unit": unit}), flush=True)
    else:
        print("%-12s%-28s%14.3f %s" % ("paraview", metric, value, unit), flush=True)


def median(values):
    values = sorted(values)
    return values[len(values) // 2]


demo = os.path.join(WORKDIR, "demo")
subprocess.run([ISR, "demo", demo, "--size", SIZE, "--timesteps", "20"], check=True, stdout=subprocess.DEVNULL)
scene_path = os.path.join(demo, "scene.isr")
with open(scene_path) as f:
    scene = json.load(f)
elements = [e["name"] if isinstance(e, dict) else e for e in scene["elements"]]
times = [t["time"] for t in scene["timesteps"]]

# The same meshes as .vtp series, one .pvd per element (what a ParaView user has today).
writer_source = ISRSceneReader(FileName=scene_path)
writer_source.UpdatePipelineInformation()
series = []
for element in elements:
    writer_source.Elements = [element]
    surface = ExtractSurface(Input=MergeBlocks(Input=writer_source))
    path = os.path.join(WORKDIR, "pvd", element + ".pvd")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    SaveData(path, proxy=surface, WriteTimeSteps=1)
    series.append(path)
    Delete(surface)
writer_source.Elements = elements

def make_view():
    view = CreateView("RenderView")
    view.ViewSize = [1280, 720]
    view.OrientationAxesVisibility = 0
    return view


def set_camera(view):
    # The same camera for both readers: the frame time depends on the pixels covered.
    view.CameraFocalPoint = [0.0, 0.0, 8.0]
    view.CameraPosition = [6.0, -28.0, 12.0]
    view.CameraViewUp = [1.0, 0.0, 0.0]
    view.CameraViewAngle = 30.0


animation = GetAnimationScene()
isr_reader = ISRSceneReader(FileName=scene_path)
isr_reader.Prefetch = 1
pvd_readers = [PVDReader(FileName=path) for path in series]
# One view per reader, each shown once and kept: what a user playing a series has.
players = {}
for name, sources in (("isr", [isr_reader]), ("pvd", pvd_readers)):
    view = make_view()
    for source in sources:
        display = Show(source, view)
        display.ColorArrayName = ["POINTS", ""]
    players[name] = (view, sources)
animation.UpdateAnimationUsingDataTimeSteps()
# paraview.simple resets the camera on a session's first Render (which was the ISR view's, so
# the two views had different cameras): render each view once, then set the camera.
for view, _ in players.values():
    Render(view)
for view, _ in players.values():
    set_camera(view)


def play(name):
    """One pass over the series in the reader's view; milliseconds per step."""
    view, sources = players[name]
    steps = []
    for t in times:
        start = time.perf_counter()
        animation.AnimationTime = t
        Render(view)
        steps.append(1000.0 * (time.perf_counter() - start))
    return steps


def read(name):
    """The readers alone (no render): one UpdatePipeline per step, including ParaView's data
    information pass over the arrays."""
    view, sources = players[name]
    steps = []
    for t in times:
        start = time.perf_counter()
        for source in sources:
            source.UpdatePipeline(t)
        steps.append(1000.0 * (time.perf_counter() - start))
    return steps


# Interleaved passes (ISR, .pvd, ISR, ...) after one warm-up pass each, so that neither reader
# gains from running later in the process (JIT-compiled shaders, warm caches).
play("isr"), play("pvd")
results = {"isr": [], "pvd": []}
reads = {"isr": [], "pvd": []}
for repeat in range(REPEATS):
    for name in ("isr", "pvd"):
        results[name] += play(name)
        reads[name] += read(name)
# The floor of a step: a frame of the same view with nothing changed (any step renders one).
static = []
view = players["isr"][0]
for i in range(5 * REPEATS):
    start = time.perf_counter()
    view.StillRender()
    static.append(1000.0 * (time.perf_counter() - start))
isr_ms, pvd_ms = median(results["isr"]), median(results["pvd"])
isr_read_ms, pvd_read_ms = median(reads["isr"]), median(reads["pvd"])
report("step_ms_isr", isr_ms, "ms")
report("step_ms_pvd", pvd_ms, "ms")
report("speedup_vs_pvd", pvd_ms / isr_ms, "x")
report("read_ms_isr", isr_read_ms, "ms")
report("read_ms_pvd", pvd_read_ms, "ms")
report("read_speedup_vs_pvd", pvd_read_ms / isr_read_ms, "x")
# speedup_vs_pvd cannot exceed pvd_ms / frame_ms_static, whatever the reader does.
report("frame_ms_static", median(static), "ms")
report("speedup_bound_by_frame", pvd_ms / median(static), "x")
