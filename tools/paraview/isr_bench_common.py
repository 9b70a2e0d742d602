"""What the pvpython benchmark scripts (`isr bench paraview`, `isr bench export`) share: the demo
scene they generate, its meshes saved as ParaView's own .pvd series, medians and the report."""
import json
import os
import subprocess

from paraview.simple import *


def median(values):
    values = sorted(values)
    return values[len(values) // 2]


def scene_contents(scene_path):
    """The element names and the time steps (as the scene file lists them) of a scene."""
    with open(scene_path) as f:
        scene = json.load(f)
    elements = [e["name"] if isinstance(e, dict) else e for e in scene["elements"]]
    return elements, scene["timesteps"]


def step_times(steps):
    """The physical times of a scene file's time steps (numbers, or objects {index, time})."""
    return [t["time"] if isinstance(t, dict) else t for t in steps]


def step_index(step, position):
    """A time step's own index (its position when the scene file lists times only)."""
    return step["index"] if isinstance(step, dict) else position


def make_demo_and_pvd(plugin, isr, workdir, size, variant=None):
    """The demo scene of `size` (20 steps) in WORKDIR/demo, and the same meshes (of `variant`, or
    the reader's default) as one .pvd series of .vtp files per element in WORKDIR/pvd: what a
    ParaView user has today. Returns the scene file's path."""
    LoadPlugin(plugin, remote=False, ns=globals())
    demo = os.path.join(workdir, "demo")
    subprocess.run([isr, "demo", demo, "--size", size, "--timesteps", "20", "--force"], check=True,
                   stdout=subprocess.DEVNULL)
    scene_path = os.path.join(demo, "scene.isr")
    elements, _ = scene_contents(scene_path)
    source = ISRSceneReader(FileName=scene_path)
    if variant:
        source.Variant = variant
    source.UpdatePipelineInformation()
    for element in elements:
        source.Elements = [element]
        surface = ExtractSurface(Input=MergeBlocks(Input=source))
        path = os.path.join(workdir, "pvd", element + ".pvd")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        SaveData(path, proxy=surface, WriteTimeSteps=1)
        Delete(surface)
    Delete(source)
    return scene_path


def run_player(script, mark, arguments):
    """Runs `script --player ARGUMENTS...` in a pvpython process of its own and returns the JSON
    it printed after `mark`."""
    output = subprocess.run(["pvpython", "--force-offscreen-rendering", script, "--player"] + list(arguments),
                            check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout
    for line in output.splitlines():
        if line.startswith(mark):
            return json.loads(line[len(mark):])
    raise RuntimeError("%s --player %s printed no result:\n%s" % (script, " ".join(arguments), output))


def reporter(suite, as_json):
    """A function printing one figure as a JSON line or a table row."""
    def report(metric, value, unit):
        if as_json:
            print(json.dumps({"suite": suite, "metric": metric, "value": value, "unit": unit}), flush=True)
        else:
            print("%-12s%-28s%14.3f %s" % (suite, metric, value, unit), flush=True)
    return report
