"""`isr bench paraview`: stepping through time in ParaView, the ISR reader against .pvd/.vtp.

Run by `isr bench paraview` as: pvpython isr_bench_paraview.py PLUGIN ISR WORKDIR SIZE REPEATS JSON
Prints the suite's figures as JSON lines (or a table). Each reader is played in a pvpython process
of its own with one render view (1280x720, the same camera): ParaView's animation scene updates
and renders every view of a session on each time change, so two views in one process would each
pay for the other's reader. A step is the change of the animation time up to the finished frame,
as when a user plays the series. Each process plays one warm-up pass, then the measured one; the
processes alternate (ISR, .pvd, ISR, ...) REPEATS times and the median over all steps is reported.
"""
import json
import os
import subprocess
import sys
import time

from paraview.simple import *

from isr_bench_common import make_demo_and_pvd, median, reporter, run_player, scene_contents, step_times

PLAYER_MARK = "isr-bench-player:"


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


def player(name, plugin, workdir):
    """One reader in this process's only view: a warm-up pass, then the measured passes.
    Prints the milliseconds of every step, read and still frame as one JSON line."""
    LoadPlugin(plugin, remote=False, ns=globals())
    scene_path = os.path.join(workdir, "demo", "scene.isr")
    elements, steps = scene_contents(scene_path)
    times = step_times(steps)
    if name in ("isr", "isr-plain"):
        reader = ISRSceneReader(FileName=scene_path)
        reader.Prefetch = 1
        sources = [reader]
    else:
        sources = [PVDReader(FileName=os.path.join(workdir, "pvd", e + ".pvd")) for e in elements]
    view = make_view()
    for source in sources:
        display = Show(source, view)
        display.ColorArrayName = ["POINTS", ""]
        # "isr": the reader's default representation, ISR Surface (time steps resident on the
        # GPU); "isr-plain": ParaView's own Surface representation of the same reader.
        if name == "isr-plain":
            display.SetRepresentationType("Surface")
    animation = GetAnimationScene()
    animation.UpdateAnimationUsingDataTimeSteps()
    # paraview.simple resets the camera on a session's first Render: render, then set it.
    Render(view)
    set_camera(view)

    window = view.GetRenderWindow()

    def play():
        # The animation scene's tick updates the view and renders it (no further Render needed:
        # a second one would count every frame twice); the step ends when the GPU has finished.
        steps = []
        for t in times:
            start = time.perf_counter()
            animation.AnimationTime = t
            window.WaitForCompletion()
            steps.append(1000.0 * (time.perf_counter() - start))
        return steps

    def read():
        # The readers alone (no render): one UpdatePipeline per step, including ParaView's data
        # information pass over the arrays.
        steps = []
        for t in times:
            start = time.perf_counter()
            for source in sources:
                source.UpdatePipeline(t)
            steps.append(1000.0 * (time.perf_counter() - start))
        return steps

    play()
    result = {"steps": play(), "reads": read()}
    # The floor of a step: a frame of the same view with nothing changed (any step renders one).
    # read() executed the pipeline again: one render first brings the view up to date.
    Render(view)
    window.WaitForCompletion()
    static = []
    for i in range(5):
        start = time.perf_counter()
        view.StillRender()
        window.WaitForCompletion()
        static.append(1000.0 * (time.perf_counter() - start))
    result["static"] = static
    print(PLAYER_MARK + json.dumps(result), flush=True)


def run_player_process(name, plugin, workdir):
    return run_player(os.path.abspath(__file__), PLAYER_MARK, [name, plugin, workdir])


def driver(plugin, isr, workdir, size, repeats, as_json):
    report = reporter("paraview", as_json)
    # The medium demo, and the same meshes as .vtp series, one .pvd per element.
    make_demo_and_pvd(plugin, isr, workdir, size)

    players = ("isr", "isr-plain", "pvd")
    results = {name: {"steps": [], "reads": [], "static": [], "ratios": []} for name in players}
    for repeat in range(repeats):
        for name in players:
            played = run_player_process(name, plugin, workdir)
            for key, values in played.items():
                results[name][key] += values
            # A process's step over its own still frame: llvmpipe's speed differs between
            # processes (by up to 2x here), a ratio within one does not.
            results[name]["ratios"].append(median(played["steps"]) / median(played["static"]))
    isr_ms, pvd_ms = median(results["isr"]["steps"]), median(results["pvd"]["steps"])
    isr_read_ms, pvd_read_ms = median(results["isr"]["reads"]), median(results["pvd"]["reads"])
    static_isr, static_pvd = median(results["isr"]["static"]), median(results["pvd"]["static"])
    plain_ms = median(results["isr-plain"]["steps"])
    steps = sorted(results["isr"]["steps"])
    p99 = steps[min(len(steps) - 1, int(0.99 * len(steps)))]
    report("step_ms_isr", isr_ms, "ms")
    report("step_ms_isr_plain_surface", plain_ms, "ms")
    report("step_ms_pvd", pvd_ms, "ms")
    report("speedup_vs_pvd", pvd_ms / isr_ms, "x")
    report("speedup_vs_plain_surface", plain_ms / isr_ms, "x")
    # The goal: a time step costs little more than a still frame of the same view (<= 1.3), and
    # steps are even (p99 / p50 <= 1.5).
    report("step_over_static_frame", median(results["isr"]["ratios"]), "x")
    report("step_over_static_frame_plain_surface", median(results["isr-plain"]["ratios"]), "x")
    report("step_over_static_frame_pvd", median(results["pvd"]["ratios"]), "x")
    report("step_p99_over_p50", p99 / isr_ms, "x")
    report("read_ms_isr", isr_read_ms, "ms")
    report("read_ms_pvd", pvd_read_ms, "ms")
    report("read_speedup_vs_pvd", pvd_read_ms / isr_read_ms, "x")
    # speedup_vs_pvd cannot exceed step_ms_pvd / frame_ms_static, whatever the reader does.
    report("frame_ms_static", static_isr, "ms")
    report("frame_ms_static_pvd", static_pvd, "ms")
    report("speedup_bound_by_frame", pvd_ms / static_isr, "x")


if sys.argv[1] == "--player":
    player(*sys.argv[2:5])
else:
    PLUGIN, ISR, WORKDIR, SIZE, REPEATS, AS_JSON = sys.argv[1:7]
    driver(PLUGIN, ISR, WORKDIR, SIZE, int(REPEATS), AS_JSON == "1")
