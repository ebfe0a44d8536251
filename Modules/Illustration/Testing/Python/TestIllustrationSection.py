# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""PVG::Illustration from Python: an egg model (an isotropic white, a layered yolk inside it)
written with vtkmodules (vtkSphereSource meshes, PNG references), cut by a stroke with
vtkPVGIllustrationSection; the section's regions, source map and colours are checked, the pieces
with vtkFeatureEdges (closed) and vtkMassProperties (volumes add up), the same stroke twice gives
the same bytes, and bad input is one line.
"""
import json
import os
import tempfile
import unittest

from vtkmodules.vtkCommonCore import vtkCommand, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkFeatureEdges, vtkMassProperties, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkRenderingCore import vtkCamera

import pvg


def write_sphere(path, radius):
    source = vtkSphereSource()
    source.SetRadius(radius)
    source.SetThetaResolution(40)
    source.SetPhiResolution(24)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(source.GetOutputPort())
    writer = vtkPLYWriter()
    writer.SetInputConnection(triangles.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


def write_png(path, width, height, colour):
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    pixels = vtkUnsignedCharArray()
    pixels.SetNumberOfComponents(3)
    pixels.SetNumberOfTuples(width * height)
    for y in range(height):
        for x in range(width):
            # VTK rows run bottom-up: image row r is VTK row height-1-r.
            pixels.SetTuple3((height - 1 - y) * width + x, *colour(x, y))
    image.GetPointData().SetScalars(pixels)
    writer = vtkPNGWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    writer.Write()


def texture(x, y):
    return ((x * 37 + y * 91) % 97 + 80, (x * 53 + y * 29) % 89 + 100, 60)


def bands(x, y):
    """Ten depth bands between rows 4 and 60 (red 20, 40, ... 200), textured green and blue."""
    band = min(9, max(0, int((y + 0.5 - 4) / 56 * 10)))
    return (20 + 20 * band, (x * 41 + y * 17) % 101 + 60, (x * 13 + y * 71) % 103 + 60)


def top_camera():
    camera = vtkCamera()
    camera.SetPosition(0, 0, 10)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    camera.ParallelProjectionOn()
    camera.SetParallelScale(1.5)
    return camera


def stroke(y):
    """Across the egg along world y on a 600x600 top view (3 world units = 600 px)."""
    s = pvg.vtkPVGStroke()
    s.SetCamera(top_camera(), 600, 600)
    for k in range(21):
        s.AddPoint(300 + 200 * (-1.4 + 2.8 * k / 20), 300 + 200 * y)
    s.SetClosedMode(0)
    return s


class IllustrationSectionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.mkdtemp(prefix="pvg-illustration-")
        write_sphere(os.path.join(cls.folder, "white.ply"), 1.0)
        write_sphere(os.path.join(cls.folder, "yolk.ply"), 0.5)
        write_png(os.path.join(cls.folder, "white.png"), 48, 48, texture)
        write_png(os.path.join(cls.folder, "yolk.png"), 64, 64, bands)
        cls.model = os.path.join(cls.folder, "egg.json")
        cls.regions = [
            {"name": "white", "mesh": "white.ply",
             "texture": {"type": "isotropic", "image": "white.png", "rect": [0, 0, 48, 48]}},
            {"name": "yolk", "mesh": "yolk.ply", "inside_of": "white",
             "texture": {"type": "layered", "image": "yolk.png",
                         "image_upper": [[0, 4], [64, 4]], "image_lower": [[0, 60], [64, 60]],
                         "upper": {"surface": "yolk"},
                         "lower": {"polyline": [[0, 0, -0.02], [0, 0, 0.02]]}}}]
        with open(cls.model, "w") as f:
            json.dump({"format": "pvg-illustration", "version": 1, "regions": cls.regions}, f)

    def section(self, y=0.05, model=None):
        filter = pvg.vtkPVGIllustrationSection()
        filter.SetModelFileName(model or self.model)
        filter.SetStroke(stroke(y))
        filter.SetPixelSize(1.0 / 120)
        filter.Update()
        return filter

    def test_section_regions_sources_and_pieces(self):
        filter = self.section()
        self.assertEqual(filter.GetErrorMessage(), "")
        image = filter.GetOutput()
        w, h, _ = image.GetDimensions()
        self.assertEqual(w, 120)  # the box's depth (2) at 1/120 of its size (2)
        region = image.GetPointData().GetArray("Region")
        source = image.GetPointData().GetArray("SourcePixel")
        colour = image.GetPointData().GetScalars()
        control = image.GetPointData().GetArray("Control")
        counts = {-1: 0, 0: 0, 1: 0}
        faithful = 0
        for i in range(w * h):
            r = int(region.GetTuple1(i))
            counts[r] += 1
            if r < 0:
                self.assertEqual(source.GetTuple2(i), (-1.0, -1.0))
                continue
            sx, sy = (int(v) for v in source.GetTuple2(i))
            expected = texture(sx, sy) if r == 0 else bands(sx, sy)
            self.assertEqual(tuple(int(v) for v in colour.GetTuple3(i)), expected)
            if r == 1:
                target = min(9, max(0, int(control.GetTuple1(i) * 10)))
                faithful += abs((int(colour.GetTuple3(i)[0]) - 20) // 20 - target) <= 1
        # The disc of radius 1 less the yolk's of radius 0.5 (about 0.05 off its centre).
        pixel = 2.0 / 120
        self.assertAlmostEqual(counts[1] * pixel ** 2, 3.14159 * (0.25 - 0.05 ** 2), delta=0.03)
        self.assertAlmostEqual(counts[0] * pixel ** 2, 3.14159 * 0.75, delta=0.05)
        self.assertGreaterEqual(faithful, 0.95 * counts[1])

        pieces = filter.GetPiecesOutput()
        edges = vtkFeatureEdges()
        edges.SetInputData(pieces)
        edges.BoundaryEdgesOn()
        edges.NonManifoldEdgesOn()
        edges.FeatureEdgesOff()
        edges.ManifoldEdgesOff()
        edges.Update()
        self.assertEqual(edges.GetOutput().GetNumberOfCells(), 0)
        volumes = pieces.GetFieldData().GetArray("PieceVolume")
        sources = pieces.GetFieldData().GetArray("PieceSource")
        whole = pieces.GetFieldData().GetArray("SourceVolume")
        total = [0.0, 0.0]
        for p in range(volumes.GetNumberOfTuples()):
            total[int(sources.GetTuple1(p))] += volumes.GetTuple1(p)
        for r in range(2):
            self.assertAlmostEqual(total[r], whole.GetTuple1(r), delta=1e-6 * whole.GetTuple1(r))
        mass = vtkMassProperties()
        mass.SetInputData(pieces)
        mass.Update()
        self.assertAlmostEqual(mass.GetVolume(), sum(total), delta=1e-3 * sum(total))

    def test_same_stroke_same_bytes(self):
        a = self.section(-0.2).GetOutput().GetPointData().GetScalars()
        b = self.section(-0.2).GetOutput().GetPointData().GetScalars()
        self.assertEqual(a.GetNumberOfTuples(), b.GetNumberOfTuples())
        self.assertTrue(all(a.GetTuple3(i) == b.GetTuple3(i) for i in range(a.GetNumberOfTuples())))

    def test_bad_input_is_one_line(self):
        regions = json.loads(json.dumps(self.regions))
        regions[1]["texture"]["type"] = "marbled"
        bad = os.path.join(self.folder, "bad.json")
        with open(bad, "w") as f:
            json.dump({"format": "pvg-illustration", "version": 1, "regions": regions}, f)
        errors = []
        filter = pvg.vtkPVGIllustrationSection()
        filter.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
        filter.GlobalWarningDisplayOff()
        filter.SetModelFileName(bad)
        filter.SetStroke(stroke(0.0))
        filter.Update()
        message = filter.GetErrorMessage()
        self.assertIn("unknown texture type 'marbled'", message)
        self.assertNotIn("\n", message)
        self.assertEqual(filter.GetOutput().GetNumberOfPoints(), 0)
        # A stroke beside the model.
        filter = self.section(1.3)
        self.assertIn("misses", filter.GetErrorMessage())


if __name__ == "__main__":
    unittest.main()
