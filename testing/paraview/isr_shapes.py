"""Models unlike the demo for the ParaView tests, as testing/isrTestShapes.h has them: the same
model scaled and moved, with 32-bit positions (as a BIN file stores them)."""
import math

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkPolyDataNormals, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkCylinderSource, vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter

OFFSET_DIRECTION = [c / math.sqrt(0.6 ** 2 + 0.48 ** 2 + 0.64 ** 2) for c in (0.6, -0.48, 0.64)]


def sphere_on_slab_with_post():
    """A sphere on a slab with a post beside it (diagonal about 3.4)."""
    append = vtkAppendPolyData()
    slab = vtkCubeSource()
    slab.SetBounds(-1.3, 1.3, -1.0, 1.0, 0.0, 0.1)
    append.AddInputConnection(slab.GetOutputPort())
    sphere = vtkSphereSource()
    sphere.SetCenter(-0.1, -0.1, 0.6)
    sphere.SetRadius(0.5)
    sphere.SetThetaResolution(64)
    sphere.SetPhiResolution(32)
    append.AddInputConnection(sphere.GetOutputPort())
    post = vtkCylinderSource()  # along y: turned to stand along z
    post.SetRadius(0.12)
    post.SetHeight(1.0)
    post.SetResolution(48)
    turn = vtkTransform()
    turn.Translate(0.85, 0.55, 0.6)
    turn.RotateX(90)
    standing = vtkTransformPolyDataFilter()
    standing.SetTransform(turn)
    standing.SetInputConnection(post.GetOutputPort())
    append.AddInputConnection(standing.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(append.GetOutputPort())
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(triangles.GetOutputPort())
    normals.SplittingOff()
    normals.Update()
    return normals.GetOutput()


def write_placed(model, scale, offset_diagonals, path):
    """Writes p' = scale * p + offset * diagonal' * direction (float32 points) as a .vtp."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    b = model.GetBounds()
    diagonal = math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    points = vtkPoints()
    points.SetDataTypeToFloat()
    for i in range(model.GetNumberOfPoints()):
        p = model.GetPoint(i)
        points.InsertNextPoint([scale * p[c] + offset_diagonals * scale * diagonal * OFFSET_DIRECTION[c]
                                for c in range(3)])
    placed = vtkPolyData()
    placed.SetPoints(points)
    placed.SetPolys(model.GetPolys())
    placed.GetPointData().SetNormals(model.GetPointData().GetNormals())
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(placed)
    writer.Write()
