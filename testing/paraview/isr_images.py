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


def rgb_pair(actual_path, expected_path):
    """The two images' RGB as numpy int arrays (rows, columns, 3), which must have one size."""
    import numpy

    def pixels(path):
        (width, height), components, data = read_png(path)
        return numpy.frombuffer(data, dtype=numpy.uint8).reshape(height, width, components)[:, :, :3].astype(int)

    a, b = pixels(actual_path), pixels(expected_path)
    if a.shape != b.shape:
        raise AssertionError("%s is %s, the other %s" % (actual_path, a.shape, b.shape))
    return a, b


def shift_tolerant_difference(actual_path, expected_path):
    """As difference(), but each pixel against the nearest colour in the 3x3 neighbourhood of the
    other image, both ways (testing/isrImageDifference.h): an edge a pixel over costs nothing,
    a wrong area counts in full."""
    import numpy

    a, b = rgb_pair(actual_path, expected_path)

    def nearest(x, y):
        height, width = x.shape[:2]
        padded = numpy.pad(y, ((1, 1), (1, 1), (0, 0)), mode="edge")
        best_largest = numpy.full((height, width), 256)
        best_sum = numpy.zeros((height, width), dtype=int)
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                d = numpy.abs(x - padded[1 + dy:1 + dy + height, 1 + dx:1 + dx + width])
                largest, total = d.max(axis=2), d.sum(axis=2)
                better = largest < best_largest
                best_largest = numpy.where(better, largest, best_largest)
                best_sum = numpy.where(better, total, best_sum)
        return best_largest, best_sum

    largest_ab, sum_ab = nearest(a, b)
    largest_ba, sum_ba = nearest(b, a)
    largest = numpy.maximum(largest_ab, largest_ba)
    total = numpy.maximum(sum_ab, sum_ba)
    return total.mean() / 3.0, float((largest > 24).mean())
