# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""PVG::Knife from Python: vtkPVGKnifeCut throws away the left of a freeform stroke over a
vtkSphereSource sphere and replays the shipped knife scripts (Data/Knife) on the shipped
sphere, checked with vtkmodules filters (vtkFeatureEdges: no open edge; vtkMassProperties: the
volumes add up); a malformed script is reported in one line with empty outputs.
"""
import os
import subprocess
import unittest

from vtkmodules.vtkFiltersCore import vtkFeatureEdges, vtkMassProperties, vtkConnectivityFilter
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkRenderingCore import vtkCamera

import pvg


def locate(name):
    result = subprocess.run([os.environ.get("PVG_BIN", "pvg"), "locate", name],
                            capture_output=True, text=True)
    return result.stdout.strip() if result.returncode == 0 else None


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
    """Sum of the volumes of the connected pieces (vtkMassProperties wants one surface)."""
    pieces = vtkConnectivityFilter()
    pieces.SetInputData(data)
    pieces.SetExtractionModeToSpecifiedRegions()
    pieces.Update()
    total = 0.0
    for region in range(pieces.GetNumberOfExtractedRegions()):
        one = vtkConnectivityFilter()
        one.SetInputData(data)
        one.SetExtractionModeToSpecifiedRegions()
        one.AddSpecifiedRegion(region)
        one.Update()
        mass = vtkMassProperties()
        mass.SetInputData(one.GetOutput())
        mass.Update()
        total += mass.GetVolume()
    return total


class KnifeCut(unittest.TestCase):
    def test_stroke_throws_away_the_left(self):
        sphere = vtkSphereSource()
        sphere.SetThetaResolution(48)
        sphere.SetPhiResolution(32)
        camera = vtkCamera()
        camera.SetPosition(0, 0, 10)
        camera.ParallelProjectionOn()
        camera.SetParallelScale(1.0)
        stroke = pvg.vtkPVGStroke()
        stroke.SetCamera(camera, 600, 600)
        for k in range(21):  # upwards along world x = 0.1: the left is x < 0.1
            stroke.AddPoint(300 + 30, 20 + 28 * k)
        stroke.SetClosedMode(0)
        knife = pvg.vtkPVGKnifeCut()
        knife.SetInputConnection(sphere.GetOutputPort())
        knife.SetStroke(stroke)
        knife.Update()
        self.assertEqual(knife.GetErrorMessage(), "")
        self.assertEqual(knife.GetMode(), "stroke")
        kept, thrown = knife.GetOutput(0), knife.GetOutputDataObject(1)
        self.assertEqual(open_edges(kept), 0)
        self.assertEqual(open_edges(thrown), 0)
        self.assertGreaterEqual(kept.GetBounds()[0], 0.1 - 1e-6)
        self.assertLessEqual(thrown.GetBounds()[1], 0.1 + 1e-6)
        self.assertAlmostEqual(volume(kept) + volume(thrown), knife.GetOriginalVolume(), places=6)
        self.assertIsNotNone(kept.GetCellData().GetArray("Cap"))

    def test_shipped_scripts_replay(self):
        model = locate("Knife/sphere.ply")
        if not model:
            raise unittest.SkipTest("Data/Knife/sphere.ply not found")
        reader = vtkPLYReader()
        reader.SetFileName(model)
        for name, mode in [("sphere-slice.json", "normal"), ("sphere-peel.json", "skin-peel"),
                           ("sphere-flap.json", "normal")]:
            knife = pvg.vtkPVGKnifeCut()
            knife.SetInputConnection(reader.GetOutputPort())
            self.assertTrue(knife.LoadScript(locate("Knife/" + name)))
            knife.Update()
            self.assertEqual(knife.GetErrorMessage(), "", name)
            self.assertEqual(knife.GetMode(), mode, name)
            kept, thrown = knife.GetOutput(0), knife.GetOutputDataObject(1)
            self.assertGreater(kept.GetNumberOfCells(), 0, name)
            self.assertEqual(open_edges(kept), 0, name)
            if name == "sphere-flap.json":  # the flap is turned, nothing is thrown away
                self.assertEqual(thrown.GetNumberOfCells(), 0)
            else:
                self.assertGreater(thrown.GetNumberOfCells(), 0, name)
                self.assertAlmostEqual(volume(kept) + volume(thrown), knife.GetOriginalVolume(),
                                       places=6)
            if mode == "skin-peel":
                self.assertAlmostEqual(knife.GetRadius(), 0.15, delta=0.01)

    def test_cap_colors_from_a_volume(self):
        """vtkPVGKnifeCapColors: the slice's caps coloured by a linear ramp through grey-ramp
        (the colour is the value's fraction of the range), the pieces still closed."""
        model = locate("Knife/sphere.ply")
        if not model:
            raise unittest.SkipTest("Data/Knife/sphere.ply not found")
        reader = vtkPLYReader()
        reader.SetFileName(model)
        knife = pvg.vtkPVGKnifeCut()
        knife.SetInputConnection(reader.GetOutputPort())
        self.assertTrue(knife.LoadScript(locate("Knife/sphere-slice.json")))
        ramp = vtkImageData()
        ramp.SetDimensions(26, 26, 26)
        ramp.SetOrigin(-1.25, -1.25, -1.25)
        ramp.SetSpacing(0.1, 0.1, 0.1)
        values = vtkFloatArray()
        values.SetNumberOfTuples(ramp.GetNumberOfPoints())
        for i in range(ramp.GetNumberOfPoints()):
            values.SetValue(i, 10.0 * ramp.GetPoint(i)[1])  # along y
        ramp.GetPointData().SetScalars(values)
        caps = pvg.vtkPVGKnifeCapColors()
        caps.SetInputConnection(knife.GetOutputPort(0))
        caps.SetVolumeData(ramp)
        caps.SetPreset("grey-ramp")
        caps.Update()
        self.assertEqual(caps.GetErrorMessage(), "")
        self.assertEqual(caps.GetPresetUsed(), "grey-ramp")
        out = caps.GetOutput()
        self.assertEqual(open_edges(out), 0)
        self.assertAlmostEqual(volume(out), volume(knife.GetOutput(0)), places=9)
        colours = out.GetPointData().GetArray("Colour")
        cap = out.GetCellData().GetArray("Cap")
        self.assertIsNotNone(out.GetCellData().GetArray("PieceId"))
        checked = 0
        for c in range(out.GetNumberOfCells()):
            if cap.GetValue(c) != 1:
                continue
            for k in range(3):
                p = out.GetCell(c).GetPointId(k)
                grey = (10.0 * out.GetPoint(p)[1] + 12.5) / 25.0
                self.assertAlmostEqual(colours.GetComponent(p, 0) / 255.0, grey, delta=0.6 / 255)
                checked += 1
        self.assertGreater(checked, 1000)

    def test_malformed_script(self):
        sphere = vtkSphereSource()
        knife = pvg.vtkPVGKnifeCut()
        knife.SetInputConnection(sphere.GetOutputPort())
        knife.SetScriptText('{"camera": {}, "events": []}')
        knife.GlobalWarningDisplayOff()
        knife.Update()
        knife.GlobalWarningDisplayOn()
        message = knife.GetErrorMessage()
        self.assertTrue(message.startswith("script: camera"), message)
        self.assertNotIn("\n", message)
        self.assertEqual(knife.GetOutput(0).GetNumberOfCells(), 0)


if __name__ == "__main__":
    unittest.main()
