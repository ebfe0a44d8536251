# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: the examples of Data/Knife with textured caps, and the cutting game's targets.

- The kiwi (an illustration model: skin, flesh, core) sliced and flapped: pieces closed, the
  slice's volumes adding up, every cap vertex textured (point scalars "Colour") with all
  three regions on the slice's cap.
- The brain caught from the default head (`pvg catch` with Data/Strokes/head-brain-left.json,
  made here), sliced by Data/Knife/head-brain-slice.json with its MRI on the cap
  (--volume, --preset): closed, volumes adding up, caps not uniform, the surface green.
- The pepper peeled (Data/Knife/pepper-peel.json) replayed too.
- --target: a preset (half) scores 1 for the cut that makes it and less for another; a
  mesh target; an unknown name exits 2 with one line, writing nothing.

Run by CTest (e2e.cli.knife-examples) with PVG_BIN and PVG_TEST_TMP; the brain and pepper
cases skip without their data, the kiwi without gimp-data.
"""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from pvg_e2e import find_head, open_edges

PVG = os.environ.get("PVG_BIN", "pvg")
TMP = os.environ.get("PVG_TEST_TMP", tempfile.gettempdir())
SOURCE = os.environ.get("PVG_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=300)


def locate(name):
    result = run("locate", name)
    return result.stdout.strip() if result.returncode == 0 else None


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def cap_colours(path):
    """The 'Colour' cell scalars of a .vtp's cap triangles and of the others."""
    mesh = read_vtp(path)
    colours = vtk_to_numpy(mesh.GetCellData().GetArray("Colour")).astype(float)
    cap = vtk_to_numpy(mesh.GetCellData().GetArray("Cap")) > 0
    assert mesh.GetPointData().GetArray("Colour") is not None
    return colours[cap], colours[~cap]


class CliKnifeExamples(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(dir=TMP, prefix="cli-knife-examples-")

    def knife(self, model, how, what, *extra, thrown=True):
        out = os.path.join(self.work, "kept.vtp")
        gone = os.path.join(self.work, "thrown.vtp")
        report = os.path.join(self.work, "r.json")
        for path in (out, gone, report):
            if os.path.exists(path):
                os.remove(path)
        args = ["knife", model, how, what, "--out", out, "--report", report, *extra]
        if thrown:
            args += ["--discarded", gone]
        result = run(*args)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            return json.load(f), out, gone

    def check_closed(self, r, out, gone=None):
        for piece in r["pieces"]:
            self.assertTrue(piece["closed"])
        for path in [out] + ([gone] if gone else []):
            cells, edges = open_edges(path)
            self.assertGreater(cells, 0)
            self.assertEqual(edges, 0, path)
        if gone:
            total = sum(p["volume"] for p in r["pieces"])
            self.assertAlmostEqual(total / r["original_volume"], 1.0, delta=1e-6)

    def test_kiwi_slice_and_flap(self):
        kiwi = locate("Knife/kiwi.json")
        self.assertIsNotNone(kiwi, "Data/Knife/kiwi.json is shipped")
        if run("locate", "gimp:Plant/leaves.pat").returncode != 0 and not os.path.exists(
                "/usr/share/gimp/2.0/patterns/Plant/leaves.pat"):
            self.skipTest("gimp-data's patterns are absent")
        png = os.path.join(self.work, "kiwi.png")
        r, out, gone = self.knife(kiwi, "--script", locate("Knife/kiwi-slice.json"), "--png", png)
        self.assertEqual(r["mode"], "normal")
        self.check_closed(r, out, gone)
        caps = r["caps"]
        self.assertEqual(caps["source"], "illustration")
        for region in ("skin", "flesh", "core"):
            self.assertGreater(caps["vertex_regions"][region], 20, region)
        self.assertLess(caps["vertices_without_region"], 0.01 * caps["coloured_vertices"])
        capped, surface = cap_colours(out)
        self.assertGreater(len(capped), 1000)
        self.assertGreater(capped.std(axis=0).max(), 10)  # a texture, not one colour
        self.assertLess(surface.std(axis=0).max(), 1e-9)  # the surface keeps its colour
        self.assertGreater(os.path.getsize(png), 1000)
        # The flap: snicked and turned, nothing thrown away, the caps textured.
        r, out, _ = self.knife(kiwi, "--script", locate("Knife/kiwi-flap.json"), thrown=False)
        self.assertTrue(any(p["deformed"] for p in r["pieces"]))
        self.assertTrue(all(p["kept"] for p in r["pieces"]))
        self.assertGreater(r["cuts"][0]["deformation_angle"], 0.1)
        self.assertGreater(r["caps"]["vertex_regions"]["flesh"], 20)

    def test_brain_with_its_mri_on_the_cap(self):
        head = find_head()
        script = locate("Knife/head-brain-slice.json")
        if not head or not script:
            self.skipTest("the default head (insighttoolkit5-examples) is absent")
        brain = os.path.join(self.work, "brain.ply")
        caught = run("catch", head, "--stroke",
                     os.path.join(SOURCE, "Data", "Strokes", "head-brain-left.json"),
                     "--surface", brain)
        self.assertEqual(caught.returncode, 0, caught.stderr)
        png = os.path.join(self.work, "brain.png")
        # The caught surface is open where the brain meets the volume's border: --close-holes.
        r, out, gone = self.knife(brain, "--script", script, "--volume", head,
                                  "--preset", "mri-brain", "--png", png, "--close-holes")
        self.assertGreater(r["holes_closed"], 0)
        self.check_closed(r, out, gone)
        self.assertEqual(r["caps"]["source"], "volume")
        self.assertEqual(r["caps"]["preset"], "mri-brain")
        self.assertEqual(r["caps"]["model_space"], "LPS")  # as pvg catch writes it
        capped, surface = cap_colours(out)
        self.assertGreater(len(capped), 500)
        # The MRI on the cap: grey and white matter differ, so the colours are not uniform.
        self.assertGreater(capped.std(axis=0).max(), 8)
        self.assertLess(surface.std(axis=0).max(), 1e-9)
        self.assertGreater(os.path.getsize(png), 1000)

    def test_pepper_peel_example(self):
        pepper = locate("pepper.ply")
        if not pepper:
            self.skipTest("../shared/data/pepper.ply is absent")
        r, out, gone = self.knife(pepper, "--script", locate("Knife/pepper-peel.json"))
        self.assertEqual(r["mode"], "skin-peel")
        self.check_closed(r, out, gone)

    def test_target_presets(self):
        sphere = locate("Knife/sphere.ply")
        half = locate("Knife/sphere-half-stroke.json")
        r, out, gone = self.knife(sphere, "--stroke", half, "--target", "half")
        self.assertEqual(r["target"], "half")
        self.assertEqual(r["target_kind"], "preset")
        self.assertAlmostEqual(r["score"], 1.0, delta=1e-9)
        r, out, gone = self.knife(sphere, "--script", locate("Knife/sphere-slice.json"),
                                  "--target", "half")
        # Kept x <= 0.4 against x >= 0: V(0..0.4) / (V(x <= 0.4) + V / 2 - V(0..0.4)), the
        # spherical caps of height 0.6 (the polyhedron within 1 %).
        cap = np.pi * 0.36 * (3 - 0.6) / 3
        ball = 4 * np.pi / 3
        between, below = ball / 2 - cap, ball - cap
        self.assertAlmostEqual(r["score"], between / (below + ball / 2 - between), delta=0.01)
        r, _, _ = self.knife(sphere, "--stroke", half, "--target", "quarter")
        self.assertAlmostEqual(r["score"], 0.5, delta=1e-9)
        # A mesh target: the sphere itself (the kept half scores its share of the volume).
        r, _, _ = self.knife(sphere, "--stroke", half, "--target", sphere)
        self.assertEqual(r["target_kind"], "mesh")
        self.assertAlmostEqual(r["score"], r["kept_volume"] / r["original_volume"], delta=1e-9)
        # An unknown name: one line, exit 2, nothing written.
        out = os.path.join(self.work, "never.vtp")
        result = run("knife", sphere, "--stroke", half, "--target", "third", "--out", out)
        self.assertEqual(result.returncode, 2)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn("half, quarter, wedge, slab", lines[0])
        self.assertFalse(os.path.exists(out))

    def test_bad_cap_options(self):
        sphere = locate("Knife/sphere.ply")
        slice_script = locate("Knife/sphere-slice.json")
        out = os.path.join(self.work, "never.vtp")
        for args, expected in ((["--preset", "mri-head"], "give --volume"),
                               (["--volume", os.path.join(self.work, "none.nii.gz")], "none.nii.gz")):
            result = run("knife", sphere, "--script", slice_script, "--out", out, *args)
            self.assertEqual(result.returncode, 2, result.stdout)
            self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
            self.assertIn(expected, result.stderr)
            self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
