"""File > Reload Files on the ISR scene reader, a case of isr_plugin_test.py (which passes itself as
`t`): a scene that a conversion rewrote with more time steps shows them after ReloadFiles (what
the menu calls), with the reader's settings kept; so does an ISR3D run converted again as its
simulation writes more outputs."""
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
    reload_growing_isr3d_run(t)


def reload_growing_isr3d_run(t):
    run = os.path.join(t.WORKDIR, "isr3d-run")
    growing = os.path.join(t.WORKDIR, "isr3d-growing")
    scene = os.path.join(t.WORKDIR, "isr3d-followed")
    for folder in (run, growing, scene):
        shutil.rmtree(folder, ignore_errors=True)
    subprocess.run([t.ISR, "demo", "--isr3d", run, "--timesteps", "3"], check=True, stdout=subprocess.DEVNULL)
    os.makedirs(growing)

    def add_outputs(*names):
        for name in names:
            shutil.copyfile(os.path.join(run, name), os.path.join(growing, name))
        subprocess.run([t.ISR, "convert", growing, "-o", scene], check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)

    add_outputs("input_stage4.ymmsl", "vessel_000000.vtp", "vessel_000240.vtp")
    reader = t.open_scene(os.path.join(scene, "scene.isr"))
    reader.Variant = "clipped"
    t.check(list(reader.TimestepValues) == [0.0, 240.0], "the run's steps in hours: %s" % list(reader.TimestepValues))
    # The lumen's closed cast starts hidden, as the scene file says; the tissues are shown.
    shown = list(reader.Elements)
    t.check("lumen" not in shown and "endothelium" in shown, "elements shown when opened: %s" % shown)
    UpdatePipeline(240.0, reader)
    add_outputs("vessel_000480.vtp")
    ReloadFiles(reader)
    reader.UpdatePipelineInformation()
    t.check(list(reader.TimestepValues) == [0.0, 240.0, 480.0],
            "after the run's third output and a reload: %s" % list(reader.TimestepValues))
    UpdatePipeline(480.0, reader)
    with open(os.path.join(scene, "scene.isr")) as f:
        document = json.load(f)
    elements = [element["name"] for element in document["elements"] if element.get("visible", True)]
    points, cells = t.expected_counts(document, "clipped", elements, 2)
    info = reader.GetDataInformation()
    t.check(cells > 0 and info.GetNumberOfCells() == cells, "the added step has %d cells, the scene file says %d"
            % (info.GetNumberOfCells(), cells))
    print("reload of a growing ISR3D run: ok")
