# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: `pvg info` and `pvg locate` on real data, and bad files reported as one line.

Run by CTest (test e2e.cli.info) with PVG_BIN set to the `pvg` executable and PVG_TEST_TMP to
a scratch folder. Data sets are found with `pvg locate`; tests that need a missing one skip.
"""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

PVG = os.environ.get("PVG_BIN", "pvg")
HEAD = "KmeansTest_T1UCharRaw.nii.gz"


def run(*args):
    return subprocess.run([PVG, *args], capture_output=True, text=True, timeout=120)


def locate(name):
    result = run("locate", name)
    return result.stdout.strip() if result.returncode == 0 else None


class InfoTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        base = os.environ.get("PVG_TEST_TMP") or tempfile.gettempdir()
        cls.tmp = os.path.join(base, "e2e-cli-info")
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)

    def info(self, path):
        result = run("info", path)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stderr, "")
        return json.loads(result.stdout)

    def assert_bad_input(self, path, *words):
        result = run("info", path)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertEqual(result.stdout, "", "nothing on stdout")
        lines = result.stderr.splitlines()
        self.assertEqual(len(lines), 1, "exactly one line on stderr: %r" % result.stderr)
        self.assertTrue(lines[0].startswith("pvg: info: " + path), lines[0])
        for word in words:
            self.assertIn(word, lines[0])

    def require(self, name):
        path = locate(name)
        if not path:
            self.skipTest(name + " not found (pvg locate)")
        return path

    def test_head_volume(self):
        head = self.require(HEAD)
        info = self.info(head)
        self.assertEqual(info["file"], head)
        self.assertEqual(info["kind"], "volume")
        self.assertEqual(info["format"], "nifti")
        self.assertEqual(info["dimensions"], [128, 128, 62])
        for got, want in zip(info["spacing"], [2, 2, 3]):
            self.assertAlmostEqual(got, want, places=5)
        self.assertEqual(info["components"], 1)
        self.assertEqual(info["scalar_type"], "int16")
        self.assertEqual(info["voxels"], 128 * 128 * 62)
        self.assertEqual(len(info["direction"]), 9)
        self.assertEqual(len(info["range"]), 1)
        low, high = info["range"][0]
        self.assertGreaterEqual(low, 0)
        self.assertLessEqual(high, 255)
        self.assertGreater(high, 100)
        bounds = info["bounds"]
        self.assertAlmostEqual(bounds[1] - bounds[0], 127 * 2, places=4)
        self.assertAlmostEqual(bounds[5] - bounds[4], 61 * 3, places=4)

    def test_rgb_volume(self):
        info = self.info(self.require("ct_perfusion.nii.gz"))
        self.assertEqual(info["dimensions"], [256, 286, 15])
        self.assertEqual(info["components"], 3)
        self.assertEqual(info["scalar_type"], "uint8")
        self.assertEqual(len(info["range"]), 3)

    def test_mesh(self):
        bunny = self.require("bunny.ply")
        info = self.info(bunny)
        self.assertEqual(info["kind"], "mesh")
        self.assertEqual(info["format"], "ply")
        self.assertEqual(info["points"], 35947)
        self.assertEqual(info["polys"], 69451)
        self.assertEqual(info["cells"], 69451)
        self.assertEqual(info["lines"], 0)
        self.assertEqual(len(info["bounds"]), 6)
        self.assertIsInstance(info["point_arrays"], list)

    def test_off_mesh(self):
        path = os.path.join(self.tmp, "tetra.off")
        with open(path, "w") as f:
            f.write("OFF\n# a tetrahedron\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
        info = self.info(path)
        self.assertEqual((info["format"], info["points"], info["polys"]), ("off", 4, 4))
        self.assertEqual(info["bounds"], [0, 1, 0, 1, 0, 1])

    def test_truncated_volume(self):
        head = self.require(HEAD)
        with open(head, "rb") as f:
            data = f.read()
        path = os.path.join(self.tmp, "truncated.nii.gz")
        with open(path, "wb") as f:
            f.write(data[: len(data) // 2])
        self.assert_bad_input(path, "truncated")

    def test_not_an_image(self):
        path = os.path.join(self.tmp, "notes.nii")
        with open(path, "w") as f:
            f.write("these are notes, not a NIfTI volume\n" * 20)
        self.assert_bad_input(path, "not a NIfTI file")
        # A text file under each of the other extensions.
        for extension in (".nrrd", ".mha", ".mhd", ".vti", ".vtk", ".slc", ".ply", ".stl",
                          ".vtp", ".obj", ".off"):
            with self.subTest(extension=extension):
                other = os.path.join(self.tmp, "notes" + extension)
                with open(other, "w") as f:
                    f.write("these are notes\n")
                self.assert_bad_input(other)

    def test_missing_empty_unknown(self):
        self.assert_bad_input(os.path.join(self.tmp, "missing.nii.gz"), "no such file")
        empty = os.path.join(self.tmp, "empty.nrrd")
        open(empty, "w").close()
        self.assert_bad_input(empty, "empty")
        unknown = os.path.join(self.tmp, "data.xyz")
        with open(unknown, "w") as f:
            f.write("x")
        self.assert_bad_input(unknown, "unknown format")
        folder = os.path.join(self.tmp, "no-dicom")
        os.makedirs(folder, exist_ok=True)
        self.assert_bad_input(folder, "no DICOM series")

    def test_usage_errors(self):
        result = run("info")
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.splitlines()), 1, result.stderr)
        result = run("info", "--help")
        self.assertEqual(result.returncode, 0)
        self.assertIn("usage: pvg info FILE", result.stdout)


class LocateTest(unittest.TestCase):
    def test_found_and_missing(self):
        result = run("locate", HEAD)
        if result.returncode == 0:
            path = result.stdout.strip()
            self.assertTrue(os.path.isabs(path), path)
            self.assertTrue(os.path.isfile(path), path)
            self.assertTrue(path.endswith(HEAD))
        missing = run("locate", "no-such-data-set.nii.gz")
        self.assertEqual(missing.returncode, 2)
        self.assertEqual(missing.stdout, "")
        self.assertEqual(len(missing.stderr.splitlines()), 1, missing.stderr)
        self.assertIn("no-such-data-set.nii.gz: not found", missing.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
