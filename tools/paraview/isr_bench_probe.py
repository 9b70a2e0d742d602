"""`isr bench probe`: ParaView's half, Plot Selection Over Time on the series `isr bench probe`
measured its own history on.

Run by `isr bench probe` as:
    pvpython isr_bench_probe.py PLUGIN ISR WORKDIR SIZE REPEATS JSON  then, per series (the demo of
    SIZE with 20 steps, the small demo with 200):  SCENE VERTEX X Y Z COLD_MS WARM_MS VALUE0 STEPS
The C++ side chose the point (a vertex of the lumen at the middle of the vessel) and timed
vtkISRPointHistory there in its own process: cold (a new cache, every step's files read) and
warm (the series resident, as in isr-viewer after playing it). Here the lumen's meshes are saved as
a .pvd series (what a ParaView user has today), and a PVD reader, an ID selection of that vertex
and PlotSelectionOverTime are created and updated, timed together, REPEATS times (median). Both
sides read wss. They must agree at the first step (the probe's point is the vertex there); later
the probe follows the place, ParaView's ID selection the vertex wherever it went.
"""
import os
import sys
import time

from paraview.simple import *
from paraview import servermanager

from isr_bench_common import median, reporter

ATTRIBUTE = "wss"


def lumen_pvd(plugin, scene, directory):
    """The scene's lumen (full variant) as a .pvd series of .vtp files in `directory`."""
    LoadPlugin(plugin, remote=False, ns=globals())
    source = ISRSceneReader(FileName=scene)
    source.Variant = "full"
    source.UpdatePipelineInformation()
    source.Elements = ["lumen"]
    surface = ExtractSurface(Input=MergeBlocks(Input=source))
    path = os.path.join(directory, "lumen.pvd")
    os.makedirs(directory, exist_ok=True)
    SaveData(path, proxy=surface, WriteTimeSteps=1)
    Delete(surface)
    Delete(source)
    return path


def paraview_history(pvd, vertex):
    """Seconds for the history with ParaView's filter, and its values."""
    start = time.perf_counter()
    reader = PVDReader(FileName=pvd)
    selection = IDSelectionSource(IDs=[0, vertex], FieldType="POINT")
    plot = PlotSelectionOverTime(Input=reader, Selection=selection)
    plot.OnlyReportSelectionStatistics = 0
    plot.UpdatePipeline()
    seconds = time.perf_counter() - start
    table = servermanager.Fetch(plot)
    block = table.GetBlock(0) if table.IsA("vtkMultiBlockDataSet") else table
    column = block.GetColumnByName(ATTRIBUTE)
    values = [column.GetValue(i) for i in range(column.GetNumberOfTuples())]
    for proxy in (plot, selection, reader):
        Delete(proxy)
    return seconds, values


def measure(report, suffix, plugin, workdir, repeats, series):
    scene, vertex, cold_ms, warm_ms, value0, steps = (series[0], int(series[1]), float(series[5]),
                                                      float(series[6]), float(series[7]), int(series[8]))
    pvd = lumen_pvd(plugin, scene, os.path.join(workdir, "pvd" + suffix))
    times = []
    for _ in range(repeats):
        seconds, values = paraview_history(pvd, vertex)
        times.append(seconds)
    if len(values) != steps:
        raise RuntimeError("%d steps from ParaView, %d from the probe" % (len(values), steps))
    if abs(values[0] - value0) > 1e-5 * max(abs(values[0]), 1e-30):
        raise RuntimeError("the probe reads %g at the first step, ParaView %g" % (value0, values[0]))
    paraview_ms = 1000 * median(times)
    report("history_ms" + suffix, cold_ms, "ms")
    report("history_ms_warm" + suffix, warm_ms, "ms")
    report("history_ms_paraview" + suffix, paraview_ms, "ms")
    report("speedup_vs_paraview" + suffix, paraview_ms / cold_ms, "x")
    report("speedup_vs_paraview_warm" + suffix, paraview_ms / warm_ms, "x")
    report("steps" + suffix, steps, "steps")


if __name__ == "__main__":
    plugin, isr, workdir, size, repeats, as_json = sys.argv[1:7]
    rest = sys.argv[7:]
    report = reporter("probe", as_json == "1")
    measure(report, "", plugin, workdir, int(repeats), rest[0:9])
    measure(report, "_200_steps", plugin, workdir, int(repeats), rest[9:18])
