# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""PVG::Cutting from Python: a sphere and a nested inner sphere cut by a stroke with
vtkPVGMeshCut, the left part thrown away with vtkPVGPieceSelection, checked with vtkmodules
filters (vtkFeatureEdges: no open edge; vtkMassProperties: the volumes add up), a chained cut of
the kept part, and bad input reported in one line.
"""
import unittest

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkFiltersCore import vtkFeatureEdges, vtkMassProperties, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource, vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkCamera

import pvg


def top_camera():
    camera = vtkCamera()
    camera.SetPosition(0, 0, 10)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    camera.ParallelProjectionOn()
    camera.SetParallelScale(2.0)
    return camera


def line_stroke(y0, y1, x0=-1.5, x1=1.5):
    """A stroke from world (x0, y0) to (x1, y1) on a 600x600 top view (2 world units = 300 px)."""
    stroke = pvg.vtkPVGStroke()
    stroke.SetCamera(top_camera(), 600, 600)
    for k in range(21):
        t = k / 20
        x, y = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
        stroke.AddPoint(300 + 150 * x, 300 + 150 * y)
    stroke.SetClosedMode(0)
    return stroke


def sphere(radius, centre=(0, 0, 0)):
    source = vtkSphereSource()
    source.SetRadius(radius)
    source.SetCenter(*centre)
    source.SetThetaResolution(48)
    source.SetPhiResolution(32)
    return source


def open_edges(data):
    edges = vtkFeatureEdges()
    edges.SetInputData(data)
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    return edges.GetOutput().GetNumberOfCells()


def volume(data):
    mass = vtkMassProperties()
    mass.SetInputData(data)
    mass.Update()
    return mass.GetVolume()


class ErrorObserver:
    def __init__(self):
        self.messages = []

    def __call__(self, caller, event, data=None):
        self.messages.append(event)


class MeshCut(unittest.TestCase):
    def test_cut_select_and_chain(self):
        outer, inner = sphere(1.0), sphere(0.4, (0.2, 0.1, 0.0))
        cut = pvg.vtkPVGMeshCut()
        cut.AddInputConnection(0, outer.GetOutputPort())
        cut.AddInputConnection(0, inner.GetOutputPort())
        cut.SetStroke(line_stroke(-0.3, 0.4))
        cut.Update()
        self.assertEqual(cut.GetErrorMessage(), "")
        self.assertEqual(cut.GetNumberOfPieces(), 4)
        pieces = cut.GetOutput()
        field = pieces.GetFieldData()
        sides = [field.GetArray("PieceSide").GetValue(i) for i in range(4)]
        self.assertEqual(sorted(sides), [-1, -1, 1, 1])
        sources = field.GetArray("SourceVolume")
        piece_volumes = field.GetArray("PieceVolume")
        piece_sources = field.GetArray("PieceSource")
        for s in range(2):
            total = sum(piece_volumes.GetValue(i) for i in range(4) if piece_sources.GetValue(i) == s)
            self.assertAlmostEqual(total / sources.GetValue(s), 1.0, delta=1e-6)

        # Throw the left part away; what stays is closed (two nested closed pieces).
        keep = pvg.vtkPVGPieceSelection()
        keep.SetInputConnection(cut.GetOutputPort())
        keep.SetModeToSide()
        keep.SetSide(1)
        keep.Update()
        thrown = pvg.vtkPVGPieceSelection()
        thrown.SetInputConnection(cut.GetOutputPort())
        thrown.InvertOn()
        thrown.Update()
        kept, gone = keep.GetOutput(), thrown.GetOutput()
        self.assertEqual(kept.GetNumberOfCells() + gone.GetNumberOfCells(), pieces.GetNumberOfCells())
        self.assertEqual(open_edges(kept), 0)
        self.assertEqual(open_edges(gone), 0)
        caps = kept.GetCellData().GetArray("Cap")
        self.assertGreater(sum(caps.GetValue(i) for i in range(caps.GetNumberOfTuples())), 0)
        # vtkMassProperties over the kept pieces: both spheres' right parts (outer + inner).
        expected = sum(piece_volumes.GetValue(i) for i in range(4) if sides[i] == 1)
        self.assertAlmostEqual(volume(kept) / expected, 1.0, delta=1e-9)

        # The largest kept piece cut again: its earlier cap stays labelled.
        largest = pvg.vtkPVGPieceSelection()
        largest.SetInputConnection(keep.GetOutputPort())
        largest.SetModeToLargest()
        again = pvg.vtkPVGMeshCut()
        again.SetInputConnection(0, largest.GetOutputPort())
        again.SetStroke(line_stroke(-1.5, 1.5, 0.1, 0.2))
        again.Update()
        self.assertEqual(again.GetErrorMessage(), "")
        self.assertEqual(again.GetNumberOfPieces(), 2)
        self.assertEqual(open_edges(again.GetOutput()), 0)
        self.assertAlmostEqual(volume(again.GetOutput()) / volume(largest.GetOutput()), 1.0, delta=1e-6)

    def test_bad_input_one_line(self):
        # An open mesh: a plane is not a solid.
        source = vtkPlaneSource()  # kept: an output port does not hold its algorithm
        plane = vtkTriangleFilter()
        plane.SetInputConnection(source.GetOutputPort())
        cut = pvg.vtkPVGMeshCut()
        cut.SetInputConnection(0, plane.GetOutputPort())
        cut.SetStroke(line_stroke(0.0, 0.0))
        observer = ErrorObserver()
        cut.AddObserver(vtkCommand.ErrorEvent, observer)
        cut.GetExecutive().AddObserver(vtkCommand.ErrorEvent, observer)
        cut.Update()
        self.assertEqual(cut.GetErrorMessage(),
                         "mesh 0: the mesh is not closed: 4 boundary edge(s) around holes "
                         "(close them first, e.g. vtkPVGCloseHoles)")
        self.assertEqual(cut.GetOutput().GetNumberOfCells(), 0)
        # A stroke that misses the model.
        ball = sphere(1.0)
        miss = pvg.vtkPVGMeshCut()
        miss.SetInputConnection(0, ball.GetOutputPort())
        miss.SetStroke(line_stroke(1.5, 1.8))
        miss.AddObserver(vtkCommand.ErrorEvent, observer)
        miss.Update()
        self.assertEqual(miss.GetErrorMessage(),
                         "stroke misses the model: it crosses none of its surfaces")
        self.assertNotIn("\n", miss.GetErrorMessage())
        # The selection wants a cut's output.
        select = pvg.vtkPVGPieceSelection()
        select.SetInputConnection(ball.GetOutputPort())
        select.AddObserver(vtkCommand.ErrorEvent, observer)
        select.Update()
        self.assertIn("PieceId", select.GetErrorMessage())


if __name__ == "__main__":
    unittest.main()
