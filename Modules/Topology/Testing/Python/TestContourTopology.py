# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""The contour topology filters from Python: read a shipped contour stack, rank the
candidates of each interspace into a vtkTable, mesh the best and another candidate, and
check the surfaces are closed; bad input is an error, not a crash.
"""
import json
import os
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkObject
from vtkmodules.vtkFiltersCore import vtkFeatureEdges

import pvg

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "..", "..", "Data", "Contours")
TMP = os.environ.get("PVG_TEST_TMP", "/tmp")


def boundary_edges(poly):
    edges = vtkFeatureEdges()
    edges.SetInputData(poly)
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.FeatureEdgesOff()
    edges.ManifoldEdgesOff()
    edges.Update()
    return edges.GetOutput().GetNumberOfCells()


class ContourTopology(unittest.TestCase):
    def test_rank_and_mesh(self):
        reader = pvg.vtkPVGContourStackReader()
        reader.SetFileName(os.path.join(DATA, "vessel-branch.json"))
        topology = pvg.vtkPVGContourTopology()
        topology.SetInputConnection(reader.GetOutputPort())
        topology.SetTopK(5)
        topology.Update()
        self.assertEqual(topology.GetErrorMessage(), "")
        table = topology.GetOutput()
        self.assertGreater(table.GetNumberOfRows(), 0)
        names = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
        for name in ("interspace", "rank", "singular_points", "objective", "candidates", "operators"):
            self.assertIn(name, names)
        self.assertGreaterEqual(topology.GetNumberOfInterspaces(), 2)
        report = json.loads(topology.GetReportJSON())
        self.assertEqual(len(report["interspaces"]), topology.GetNumberOfInterspaces())
        # The branch: one contour over two, joined by one E1_SI in the best candidate.
        branch = report["interspaces"][1]
        self.assertEqual(branch["singular_points"], 1)
        self.assertTrue(branch["top"][0]["operators"]["upper"][0].startswith("E1_SI"))

        for choice, smoothing in ((0, pvg.vtkPVGContourStackMesher.LOOP), (1, pvg.vtkPVGContourStackMesher.INTERPOLATING)):
            mesher = pvg.vtkPVGContourStackMesher()
            mesher.SetInputConnection(reader.GetOutputPort())
            mesher.SetChoice(1, choice)
            mesher.SetSmoothing(smoothing)
            mesher.Update()
            self.assertEqual(mesher.GetErrorMessage(), "")
            self.assertTrue(mesher.GetInitialMeshValid())
            self.assertEqual(mesher.GetEulerCharacteristic(), mesher.GetExpectedEulerCharacteristic())
            self.assertGreater(mesher.GetOutput().GetNumberOfPolys(), 100)
            self.assertEqual(boundary_edges(mesher.GetOutput()), 0)

    def test_mesher_from_the_topology_port(self):
        # The mesher reads the stack-wide candidates from the topology filter's second output:
        # choosing another candidate re-runs the mesher only, not the enumeration.
        reader = pvg.vtkPVGContourStackReader()
        reader.SetFileName(os.path.join(DATA, "handle.json"))
        topology = pvg.vtkPVGContourTopology()
        topology.SetInputConnection(reader.GetOutputPort())
        runs = []
        topology.AddObserver("EndEvent", lambda *args: runs.append(1))
        mesher = pvg.vtkPVGContourStackMesher()
        mesher.SetInputConnection(reader.GetOutputPort())
        mesher.SetTopologyConnection(topology.GetOutputPort(1))
        mesher.Update()
        self.assertEqual(mesher.GetErrorMessage(), "")
        stack = topology.GetOutput(1)
        self.assertGreater(stack.GetNumberOfRows(), 1)
        self.assertEqual(stack.GetColumnByName("components").GetValue(0), mesher.GetComponents())
        first = (mesher.GetEulerCharacteristic(), mesher.GetOutput().GetNumberOfPolys())
        self.assertEqual(first[0], 0)  # the handle: genus 1
        eulers = {first[0]}
        for k in range(1, stack.GetNumberOfRows()):
            mesher.SetCandidate(k)
            mesher.Update()
            self.assertEqual(mesher.GetErrorMessage(), "")
            self.assertEqual(mesher.GetEulerCharacteristic(), mesher.GetExpectedEulerCharacteristic())
            eulers.add(mesher.GetEulerCharacteristic())
        self.assertEqual(len(runs), 1)
        self.assertGreater(len(eulers), 1)  # other candidates are other topologies
        topology.SetRanking(pvg.vtkPVGContourTopology.DISSERTATION)
        mesher.SetCandidate(0)
        mesher.Update()
        self.assertEqual(len(runs), 2)
        mesher.SetCandidate(stack.GetNumberOfRows() + 50)
        vtkObject.GlobalWarningDisplayOff()
        mesher.Update()
        vtkObject.GlobalWarningDisplayOn()
        self.assertIn("no stack candidate", mesher.GetErrorMessage())

    def test_count_only_and_bad_input(self):
        reader = pvg.vtkPVGContourStackReader()
        reader.SetFileName(os.path.join(DATA, "siblings-3-6.json"))
        topology = pvg.vtkPVGContourTopology()
        topology.SetInputConnection(reader.GetOutputPort())
        topology.CountOnlyOn()
        topology.Update()
        self.assertEqual(topology.GetCandidateCount(0), 2100)
        self.assertEqual(topology.GetUsedSingularPoints(0), 3)

        bad = os.path.join(TMP, "pvg-bad-stack.json")
        with open(bad, "w") as f:
            json.dump({"slices": [{"z": 0, "contours": [[[0, 0], [10, 10], [10, 0], [0, 10]]]}]}, f)
        vtkObject.GlobalWarningDisplayOff()
        reader.SetFileName(bad)
        reader.Update()
        vtkObject.GlobalWarningDisplayOn()
        self.assertIn("slice 0", reader.GetErrorMessage())
        self.assertIn("contour 0", reader.GetErrorMessage())
        self.assertEqual(reader.GetOutput().GetNumberOfCells(), 0)


if __name__ == "__main__":
    sys.exit(0 if unittest.main(exit=False).result.wasSuccessful() else 1)
