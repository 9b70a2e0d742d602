"""File > Reload Files on the ISR scene reader, a case of isr_plugin_test.py (which passes itself as
`t`): a scene that a conversion rewrote with more time steps shows them after ReloadFiles (what
the menu calls), with the reader's settings kept."""
import json
import os
import shutil
import subprocess

from paraview.simple import ReloadFiles, UpdatePipeline


def write_live(t, steps, live):
    """The demo of `steps` steps into `live`, its scene file renamed in last (as a conversion
    commits it)."""
    source = os.path.join(t.WORKDIR, "reload-%d" % steps)
    if not os.path.exists(os.path.join(source, "scene.isr")):
        subprocess.run([t.ISR, "demo", source, "--size", "small", "--timesteps", str(steps)], check=True,
                       stdout=subprocess.DEVNULL)
    for folder, _, files in os.walk(source):
        target = os.path.join(live, os.path.relpath(folder, source))
        os.makedirs(target, exist_ok=True)
        for name in files:
            if name != "scene.isr":
                shutil.copyfile(os.path.join(folder, name), os.path.join(target, name))
    shutil.copyfile(os.path.join(source, "scene.isr"), os.path.join(live, "scene.isr.new"))
    os.replace(os.path.join(live, "scene.isr.new"), os.path.join(live, "scene.isr"))


def case_reload(t):
    live = os.path.join(t.WORKDIR, "reload-live")
    shutil.rmtree(live, ignore_errors=True)
    os.makedirs(live)
    write_live(t, 3, live)
    reader = t.open_scene(os.path.join(live, "scene.isr"))
    reader.Variant = "clipped"
    UpdatePipeline(reader.TimestepValues[-1], reader)
    t.check(len(reader.TimestepValues) == 3, "3 time steps before, %d read" % len(reader.TimestepValues))
    write_live(t, 5, live)
    ReloadFiles(reader)
    reader.UpdatePipelineInformation()
    t.check(len(reader.TimestepValues) == 5, "5 time steps after the reload, %d read" % len(reader.TimestepValues))
    t.check(reader.Variant == "clipped", "the reload lost the variant (%s)" % reader.Variant)
    UpdatePipeline(reader.TimestepValues[-1], reader)
    with open(os.path.join(live, "scene.isr")) as f:
        document = json.load(f)
    points, cells = t.expected_counts(document, "clipped", ["stent", "lumen", "wall"], 4)
    info = reader.GetDataInformation()
    t.check(info.GetNumberOfCells() == cells, "the newest step has %d cells, the scene file says %d"
            % (info.GetNumberOfCells(), cells))
    print("reload: ok")
