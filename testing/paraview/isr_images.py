"""Image comparison shared by the ParaView tests (pvpython, pvbatch and the GUI's script)."""
from vtkmodules.vtkIOImage import vtkPNGReader


def read_png(path):
    """(width, height), components, the pixels' bytes."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    return image.GetDimensions()[:2], scalars.GetNumberOfComponents(), bytes(memoryview(scalars))


def difference(actual_path, expected_path):
    """(mean absolute difference per channel, fraction of pixels off by more than 24)."""
    (size_a, comp_a, a) = read_png(actual_path)
    (size_b, comp_b, b) = read_png(expected_path)
    if size_a != size_b:
        raise AssertionError("%s is %s, the baseline %s" % (actual_path, size_a, size_b))
    pixels = size_a[0] * size_a[1]
    total, above = 0, 0
    for i in range(pixels):
        largest = 0
        for c in range(3):
            d = abs(a[i * comp_a + c] - b[i * comp_b + c])
            total += d
            largest = max(largest, d)
        if largest > 24:
            above += 1
    return total / (3.0 * pixels), above / float(pixels)
