# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: pvg-studio's Illustration workflow replays cuts and modeling sessions.

  pvg-studio --workflow illustration [--model MODEL.json] --illustration-script S.json
             [--section OUT.png] [--save-illustration-script REC.json] --screenshot OUT.png

- a replayed cut of the shipped egg gives the section `pvg illustrate --section` writes (every
  pixel, alpha included), and the screenshot shows the section;
- a modeling script (the yolk made isotropic from a GIMP wood pattern, the white layered
  between two strokes on its image, bounded by the white's and the yolk's surfaces) saves a
  model that `pvg illustrate` opens and cuts, with the types the script gave; the script the
  studio recorded replays to the same model;
- a bad script or model exits 2 with one line on stderr and writes no PNG.

Run with /usr/bin/python3 under an X server (xvfb-run -a); PVG_STUDIO_BIN, PVG_BIN and
PVG_SOURCE_DIR name the binaries and the source tree. Skips where the egg's installed images
(gimp-data, insighttoolkit5-examples) are missing.
"""
import json
import os
import subprocess
import unittest

import numpy as np
from pvg_e2e import StudioTestCase

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

SOURCE = os.environ.get("PVG_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EGG = os.path.join(SOURCE, "Data", "Illustration", "egg.json")
STROKE = os.path.join(SOURCE, "Data", "Illustration", "egg-cut.json")


def read_rgba(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    return vtk_to_numpy(scalars).reshape(height, width, scalars.GetNumberOfComponents())


class StudioIllustrationTest(StudioTestCase):
    folder_prefix = "studio-illustration-"

    cli_section = None  # pvg illustrate's section of the egg, made once
    cli_problem = None

    def setUp(self):
        super().setUp()
        self.pvg = os.environ.get("PVG_BIN")
        if not self.pvg or not os.path.exists(self.pvg):
            self.skipTest("PVG_BIN does not name the pvg binary")
        cls = type(self)
        if cls.cli_section is None and cls.cli_problem is None:
            path = os.path.join(self.folder, "cli-section.png")
            probe = subprocess.run([self.pvg, "illustrate", EGG, "--cut", STROKE, "--section",
                                    path], capture_output=True, text=True, timeout=300)
            if probe.returncode == 0:
                cls.cli_section = read_rgba(path)
            else:
                cls.cli_problem = probe.stderr.strip()
        if cls.cli_problem is not None:
            self.skipTest("the shipped egg does not open here: " + cls.cli_problem)
        with open(STROKE) as f:
            self.stroke = json.load(f)

    def script(self, name, actions):
        path = os.path.join(self.folder, name)
        with open(path, "w") as f:
            json.dump({"format": "pvg-illustration-script", "version": 1, "actions": actions}, f)
        return path

    def studio(self, *args):
        return self.run_studio("--workflow", "illustration", "--size", "1000x700", *args)

    def test_replayed_cut_gives_the_commands_section(self):
        script = self.script("cut.json", [{"op": "cut", "stroke": self.stroke}])
        section = os.path.join(self.folder, "studio-section.png")
        shot = os.path.join(self.folder, "shot.png")
        result = self.studio("--model", EGG, "--illustration-script", script,
                             "--section", section, "--screenshot", shot)
        self.assertEqual(result.returncode, 0, result.stderr)
        ours = read_rgba(section)
        theirs = type(self).cli_section
        self.assertEqual(ours.shape, theirs.shape)
        self.assertTrue(np.array_equal(ours, theirs), "the sections differ in %d values" %
                        int((ours != theirs).sum()))
        # The view shows the textured section: the yolk's browns and the white's pale paper.
        pixels = read_rgba(shot)[:, :, :3].astype(int)
        brown = (pixels[:, :, 0] - pixels[:, :, 2] > 40) & (pixels[:, :, 0] < 200)
        self.assertGreater(int(brown.sum()), 2000, "no yolk section in the screenshot")

    def test_modeling_script_saves_a_model_the_pipeline_opens(self):
        saved = os.path.join(self.folder, "edited", "egg-edited.json")
        os.makedirs(os.path.dirname(saved))
        actions = [
            {"op": "cut", "stroke": self.stroke},
            {"op": "select", "region": "yolk"},
            {"op": "type", "region": "yolk", "type": "isotropic"},
            {"op": "image", "region": "yolk", "image": "gimp:Wood/wood2.pat"},
            {"op": "rect", "region": "yolk", "rect": [4, 4, 60, 60]},
            {"op": "type", "region": "white", "type": "layered"},
            {"op": "image_bound", "region": "white", "bound": "upper",
             "points": [[10, 10], [60, 14], [110, 10]]},
            {"op": "image_bound", "region": "white", "bound": "lower",
             "points": [[10, 100], [60, 110], [110, 100]]},
            {"op": "bound_surface", "region": "white", "bound": "upper", "surface": "white"},
            {"op": "bound_surface", "region": "white", "bound": "lower", "surface": "yolk"},
            {"op": "save", "path": saved},
        ]
        script = self.script("model.json", actions)
        recorded = os.path.join(self.folder, "recorded.json")
        shot = os.path.join(self.folder, "model.png")
        result = self.studio("--illustration-script", script, "--save-illustration-script",
                             recorded, "--screenshot", shot)
        if "Wood/wood2.pat" in result.stderr:
            self.skipTest("needs gimp-data's Wood/wood2.pat")
        self.assertEqual(result.returncode, 0, result.stderr)
        report = os.path.join(self.folder, "report.json")
        cli = subprocess.run([self.pvg, "illustrate", saved, "--cut", STROKE, "--report", report],
                             capture_output=True, text=True, timeout=300)
        self.assertEqual(cli.returncode, 0, cli.stderr)
        with open(report) as f:
            regions = {r["name"]: r for r in json.load(f)["regions"]}
        self.assertEqual(regions["yolk"]["type"], "isotropic")
        self.assertEqual(regions["white"]["type"], "layered")
        self.assertGreater(regions["yolk"]["pixels"], 1000)
        with open(saved) as f:
            model = json.load(f)
        for region in model["regions"]:
            self.assertFalse(os.path.isabs(region["mesh"]), "paths relative to the file")
        # The recording holds the same actions and replays to the same model.
        with open(recorded) as f:
            self.assertEqual([a["op"] for a in json.load(f)["actions"]],
                             [a["op"] for a in actions])
        again = os.path.join(self.folder, "edited", "again.json")
        with open(recorded) as f:
            replay = json.load(f)
        replay["actions"][-1]["path"] = again
        result = self.studio("--illustration-script", self.script("replay.json", replay["actions"]),
                             "--screenshot", os.path.join(self.folder, "again.png"))
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(again) as f:
            self.assertEqual(json.load(f), model)

    def test_bad_input_exits_2_with_one_line(self):
        with open(os.path.join(self.folder, "broken.json"), "w") as f:
            f.write('{"format": "pvg-illustration", "version": 1, "regions": []}')
        cases = {
            "unknown-op": ["--illustration-script", self.script("unknown-op.json", [{"op": "fly"}])],
            "no-region": ["--illustration-script",
                          self.script("no-region.json", [{"op": "select", "region": "shell"}])],
            "outside": ["--illustration-script", self.script("outside.json", [
                {"op": "rect", "region": "white", "rect": [0, 0, 5000, 10]}])],
            "over-input": ["--illustration-script", self.script("over-input.json", [
                {"op": "save", "path": EGG}])],
            "model": ["--model", os.path.join(self.folder, "broken.json")],
        }
        with open(EGG) as f:
            egg_before = f.read()
        for name, args in cases.items():
            with self.subTest(case=name):
                out = os.path.join(self.folder, name + ".png")
                result = self.studio(*args, "--screenshot", out)
                self.assertEqual(result.returncode, 2, result.stderr)
                lines = result.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, result.stderr)
                self.assertFalse(os.path.exists(out))
        with open(EGG) as f:
            self.assertEqual(f.read(), egg_before, "the model read was not overwritten")


if __name__ == "__main__":
    unittest.main()
