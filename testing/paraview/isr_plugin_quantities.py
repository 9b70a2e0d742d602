"""ISR Quantities Over Time, a case of isr_plugin_test.py (which passes itself as `t`): on the scene
reader the filter's table is `isr stats --csv`'s, row for row and column for column (serially
here, gathered from two ranks in the parallel case: `check_table`); on the series of .vtm files
ParaView saves from the reader (another reader's multiblock, its blocks named in the files) it
gives the same vessel; the table comes without time steps and shows in a spreadsheet. The
filter's proxy is the plugin's (loaded into `t`'s namespace)."""
import csv
import io
import math
import os
import subprocess

from paraview import servermanager
from paraview.simple import CreateView, CreateWriter, Delete, Render, Show, XMLMultiBlockDataReader


def stats_csv(t, scene, variant):
    """isr stats' CSV: the header and the rows as numbers (NaN for an empty cell)."""
    text = subprocess.run([t.ISR, "stats", scene, "--csv", "--variant", variant], check=True,
                          stdout=subprocess.PIPE, universal_newlines=True).stdout
    lines = list(csv.reader(io.StringIO(text)))
    return lines[0], [[float(cell) if cell else math.nan for cell in line] for line in lines[1:]]


def same(actual, expected, relative):
    if math.isnan(expected):
        return math.isnan(actual)
    return abs(actual - expected) <= relative * max(1.0, abs(expected))


def check_table(t, scene, variant, quantities):
    """The filter's table (fetched: every rank's pieces gathered) against isr stats'."""
    table = servermanager.Fetch(quantities)
    header, rows = stats_csv(t, scene, variant)
    names = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
    t.check(names == header, "columns %s, isr stats %s" % (names, header))
    t.check(table.GetNumberOfRows() == len(rows), "%d rows, isr stats %d" % (table.GetNumberOfRows(), len(rows)))
    for r, row in enumerate(rows):
        for c, expected in enumerate(row):
            actual = table.GetValue(r, c).ToDouble()
            # The CSV has 9 significant digits.
            t.check(same(actual, expected, 1e-7), "row %d, %s: %r, isr stats %r" % (r, header[c], actual, expected))
    return table


def case_quantities(t):
    scene, document = t.demo_scene()
    reader = t.open_scene(scene)
    quantities = t.ISRQuantitiesOverTime(Input=reader)
    table = check_table(t, scene, "full", quantities)
    steps = quantities.GetDataInformation().DataInformation.GetNumberOfTimeSteps()
    t.check(steps == 0, "the table has %d time steps" % steps)
    t.check(table.GetNumberOfRows() == len(document["timesteps"]), "not a row a step")
    sheet = CreateView("SpreadSheetView")
    Show(quantities, sheet)
    Render(sheet)
    shown = sheet.GetClientSideObject().GetNumberOfRows()
    t.check(shown == len(document["timesteps"]), "the spreadsheet shows %d rows" % shown)
    Delete(sheet)

    # The same scene saved by ParaView as a series of .vtm files and read back as a file series by
    # its own reader: the blocks keep the elements' names, so the same quantities.
    folder = os.path.join(t.WORKDIR, "quantities-vtm")
    os.makedirs(folder, exist_ok=True)
    files = []
    for step, time in enumerate(reader.TimestepValues):
        files.append(os.path.join(folder, "scene_%d.vtm" % step))
        writer = CreateWriter(files[-1], reader)
        writer.UpdatePipeline(time)
        Delete(writer)
    series = XMLMultiBlockDataReader(FileName=files)
    series.UpdatePipelineInformation()
    t.check(list(series.TimestepValues) == list(reader.TimestepValues),
            "the .vtm series' times %s, the scene's %s" % (series.TimestepValues, reader.TimestepValues))
    again = servermanager.Fetch(t.ISRQuantitiesOverTime(Input=series))
    t.check(again.GetNumberOfRows() == table.GetNumberOfRows(), "the .vtm series: %d rows" % again.GetNumberOfRows())
    for name in ("lumen_volume", "minimum_area", "area_stenosis_percent", "neointima_volume", "lumen.wss.mean"):
        for r in range(table.GetNumberOfRows()):
            a = again.GetColumnByName(name).GetValue(r)
            b = table.GetColumnByName(name).GetValue(r)
            # The axis may be the lumen's principal axis there (no ISRAxis in the files): 1 %.
            t.check(same(a, b, 0.01), ".vtm series, row %d, %s: %r, from the scene %r" % (r, name, a, b))
    print("quantities: ok")
