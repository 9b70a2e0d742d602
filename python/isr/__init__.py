"""ISR Viewer's VTK modules for Python (pvpython, pvbatch): the readers, the render passes, the
scene view, the MP4 writer and the quantities over time (vtkISRQuantitiesOverTime); the BIN
format, the scene model and the analyses, plain C++, are not wrapped.

    from isr import vtkISRSSAOPass, vtkISRShadowCubePass, vtkISRSceneReader

The modules are ParaView's VTK's (import them in a ParaView Python); each is also importable on
its own, e.g. ``isr.vtkISRPasses``.
"""
from .vtkISRReader import *  # noqa: F401,F403
from .vtkISRPasses import *  # noqa: F401,F403
from .vtkISRView import *  # noqa: F401,F403
from .vtkISRExport import *  # noqa: F401,F403
from .vtkISRFilters import *  # noqa: F401,F403
