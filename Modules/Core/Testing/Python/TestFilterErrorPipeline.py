# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""VTK's error convention from Python: a PVG filter that fails stops the pipeline.

An upstream PVG filter fails (a mesh reader given a missing file; a stroke sweep without a
stroke). It raises ErrorEvent with a one-line message, which an observer receives, keeps
GetErrorMessage(), and returns 0 from RequestData, so the executive does not call the
RequestData of the filter downstream (a Python algorithm counting its calls, and a PVG
mesh writer that then writes nothing).
"""
import os
import sys
import tempfile
import unittest

from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData, vtkStructuredGrid
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase

import pvg


class Counting(VTKPythonAlgorithmBase):
    """Passes its input through and counts its RequestData calls."""

    def __init__(self, data_type):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, inputType=data_type,
                                        nOutputPorts=1, outputType=data_type)
        self.calls = 0
        self.data_type = data_type

    def RequestData(self, request, in_info, out_info):
        self.calls += 1
        cls = {"vtkPolyData": vtkPolyData, "vtkStructuredGrid": vtkStructuredGrid}[self.data_type]
        cls.GetData(out_info, 0).ShallowCopy(cls.GetData(in_info[0], 0))
        return 1


class Errors:
    """Collects the ErrorEvent messages of the objects it observes."""

    CallDataType = VTK_STRING  # VTK passes the message text

    def __init__(self, *objects):
        self.messages = []
        for o in objects:
            o.AddObserver(vtkCommand.ErrorEvent, self)

    def __call__(self, caller, event, calldata=None):
        self.messages.append(calldata)


class FilterErrorPipelineTest(unittest.TestCase):
    def test_failed_reader_stops_downstream(self):
        missing = os.path.join(tempfile.mkdtemp(prefix="pvg-error-"), "missing.vtp")
        reader = pvg.vtkPVGMeshReader()
        reader.SetFileName(missing)
        downstream = Counting("vtkPolyData")
        downstream.SetInputConnection(reader.GetOutputPort())
        errors = Errors(reader, reader.GetExecutive())
        self.assertEqual(downstream.GetExecutive().Update(), 0)
        self.assertEqual(downstream.calls, 0, "the downstream filter ran after a failure")
        self.assertTrue(errors.messages, "no ErrorEvent was raised")
        self.assertIn(reader.GetErrorMessage(), errors.messages[0])
        self.assertTrue(reader.GetErrorMessage().startswith(missing))
        self.assertNotIn("\n", reader.GetErrorMessage())
        self.assertEqual(reader.GetOutput().GetNumberOfPoints(), 0)

    def test_sweep_without_stroke_stops_writer(self):
        volume = vtkImageData()
        volume.SetDimensions(4, 4, 4)
        volume.AllocateScalars(3, 1)  # VTK_UNSIGNED_CHAR
        sweep = pvg.vtkPVGStrokeSweep()
        sweep.SetInputData(volume)
        downstream = Counting("vtkStructuredGrid")
        downstream.SetInputConnection(sweep.GetOutputPort())
        errors = Errors(sweep, sweep.GetExecutive())
        downstream.Update()
        self.assertEqual(downstream.calls, 0)
        self.assertEqual(sweep.GetErrorMessage(), "no stroke is set")
        self.assertIn("no stroke is set", errors.messages[0])
        # Updated again with nothing changed, the sweep runs again and fails again: the
        # downstream filter never sees its empty output as up to date.
        self.assertEqual(downstream.GetExecutive().Update(), 0)
        self.assertEqual(downstream.calls, 0)

    def test_writer_downstream_writes_nothing(self):
        folder = tempfile.mkdtemp(prefix="pvg-error-")
        reader = pvg.vtkPVGMeshReader()
        reader.SetFileName(os.path.join(folder, "missing.stl"))
        writer = pvg.vtkPVGMeshWriter()
        writer.SetInputConnection(reader.GetOutputPort())
        out = os.path.join(folder, "out.vtp")
        writer.SetFileName(out)
        Errors(reader, reader.GetExecutive(), writer)
        self.assertFalse(writer.Write())
        self.assertFalse(os.path.exists(out))
        self.assertIn("upstream failed", writer.GetErrorMessage())


if __name__ == "__main__":
    sys.exit(unittest.main())
