# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: pvg-studio's contour topology workflow shows a stack's candidates and a mesh.

  pvg-studio --workflow topology --contours Data/Contours/vessel-branch.json --size 1100x750
             [--choose I] --screenshot OUT.png

must show the picked candidate's smoothed mesh in the main view and, in the strip along the
bottom of the view, one small preview per listed candidate (vessel-branch has 6: 1 x 3 x 2
over its three interspaces), the picked one on a blue background; --choose 1 shows another
mesh than --choose 0; a bad contour file exits 2 with one line on stderr and writes no PNG.
The studio lists the stack's candidates in the order `pvg topology` ranks them (both go through
pvg::RankStack): its --candidates-out JSON equals the head of the CLI report's stack_candidates.

Run with /usr/bin/python3 under an X server (xvfb-run -a); the binary comes from PVG_STUDIO_BIN,
the source tree from PVG_SOURCE_DIR (default: this file's checkout). Reads PNGs with vtkmodules
(never `import vtk`, which maps Debian's Qt5 VTK support in).
"""
import json
import os
import subprocess
import unittest

import numpy as np
from pvg_e2e import StudioTestCase, read_png

SOURCE = os.environ.get("PVG_SOURCE_DIR") or os.path.dirname(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STACK = os.path.join(SOURCE, "Data", "Contours", "vessel-branch.json")
BACKGROUND = np.array([28, 31, 38])        # the main view, 0.11 0.12 0.15
THUMB_BACKGROUND = np.array([41, 43, 54])  # a thumbnail, 0.16 0.17 0.21
PICKED_BACKGROUND = np.array([61, 79, 115])  # the picked thumbnail, 0.24 0.31 0.45
STRIP_FRACTION = 0.22                      # pvgTopologyWorkflow.cxx
CANDIDATES = 6                             # listed for vessel-branch.json
WIDTH, HEIGHT = 1100, 750


def near(pixels, colour, tolerance=6):
    return np.abs(pixels - colour).sum(axis=2) < tolerance


def mesh_mask(pixels):
    """The mesh's bone colour, shaded: red over blue, clearly brighter than the backgrounds."""
    r, b = pixels[..., 0], pixels[..., 2]
    return (r > 70) & (r > b + 8)


class StudioTopologyTest(StudioTestCase):
    folder_prefix = "studio-topology-"

    def setUp(self):
        super().setUp()

    def screenshot(self, name, *args):
        out = os.path.join(self.folder, name)
        result = self.run_studio("--workflow", "topology", "--contours", STACK,
                                 "--size", f"{WIDTH}x{HEIGHT}", *args, "--screenshot", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.isfile(out))
        return read_png(out)

    def split(self, pixels):
        """The main view and the thumbnail strip, found by their background colours."""
        view = (near(pixels, BACKGROUND) | near(pixels, THUMB_BACKGROUND)
                | near(pixels, PICKED_BACKGROUND))
        ys, xs = np.nonzero(view)
        left, top, right, bottom = xs.min(), ys.min(), xs.max(), ys.max()
        self.assertGreater(right - left, 0.5 * WIDTH)
        strip_top = bottom + 1 - int(round(STRIP_FRACTION * (bottom + 1 - top)))
        return (pixels[top:strip_top - 2, left:right + 1],
                pixels[strip_top + 2:bottom + 1, left:right + 1])

    def thumbnails(self, strip):
        width = strip.shape[1] / CANDIDATES
        return [strip[:, int(i * width) + 2:int((i + 1) * width) - 2] for i in range(CANDIDATES)]

    def test_mesh_and_thumbnails(self):
        main, strip = self.split(self.screenshot("best.png"))
        self.assertGreater(mesh_mask(main).mean(), 0.05, "no mesh in the main view")
        thumbs = self.thumbnails(strip)
        for i, thumb in enumerate(thumbs):
            self.assertGreater(mesh_mask(thumb).mean(), 0.03, f"no preview in thumbnail {i}")
        picked = [near(t, PICKED_BACKGROUND).mean() > 0.2 for t in thumbs]
        self.assertEqual(picked, [True] + [False] * (CANDIDATES - 1))
        # Distinct previews: every pair differs in its mesh pixels (identical previews give 0;
        # the evidence ranking lists candidates 4 and 5, which differ only in which small
        # section of the last interspace is capped, about 1.5 % apart at thumbnail size).
        masks = [mesh_mask(t) for t in thumbs]
        columns = min(m.shape[1] for m in masks)
        masks = [m[:, :columns] for m in masks]
        for i in range(CANDIDATES):
            for j in range(i + 1, CANDIDATES):
                differ = (masks[i] ^ masks[j]).sum() / max(1, (masks[i] | masks[j]).sum())
                self.assertGreater(differ, 0.01, f"thumbnails {i} and {j} look alike")

    def test_choose_shows_another_candidate(self):
        best_main, _ = self.split(self.screenshot("best.png"))
        other_main, other_strip = self.split(self.screenshot("other.png", "--choose", "1"))
        self.assertEqual(best_main.shape, other_main.shape)
        a, b = mesh_mask(best_main), mesh_mask(other_main)
        self.assertGreater(b.mean(), 0.05, "no mesh in the main view")
        self.assertGreater((a ^ b).sum() / (a | b).sum(), 0.05,
                           "--choose 1 shows the same mesh as the best")
        picked = [near(t, PICKED_BACKGROUND).mean() > 0.2 for t in self.thumbnails(other_strip)]
        self.assertEqual(picked.index(True), 1)

    def assert_fails(self, *args):
        out = os.path.join(self.folder, "bad.png")
        result = self.run_studio("--workflow", "topology", *args, "--screenshot", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = [line for line in result.stderr.splitlines() if line.strip()]
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertFalse(os.path.exists(out))
        return lines[0]

    def test_bad_contour_file_exits_2(self):
        bad = os.path.join(self.folder, "crossing.json")
        with open(bad, "w") as f:
            f.write('{"slices":[{"z":0,"contours":[[[0,0],[4,4],[4,0],[0,4]]]},'
                    '{"z":1,"contours":[[[0,0],[4,0],[4,4]]]}]}')
        self.assertIn("crossing.json", self.assert_fails("--contours", bad))
        self.assertIn("missing.json",
                      self.assert_fails("--contours", os.path.join(self.folder, "missing.json")))

    def test_studio_ranks_as_the_cli(self):
        """The same candidates in the same order for several stacks.

        Compared by components, singular points and objective: the studio's contours pass
        through vtkPolyData (float32), so among per-interspace candidates of exactly equal cost
        the index of a candidate in its interspace's list may differ from the CLI's.
        """
        for name in ("vessel-branch.json", "siblings-3-6.json", "ring-closing.json"):
            stack = os.path.join(SOURCE, "Data", "Contours", name)
            listed = os.path.join(self.folder, "listed-" + name)
            result = self.run_studio("--workflow", "topology", "--contours", stack,
                                     "--candidates-out", listed, "--size", "600x400",
                                     "--screenshot", os.path.join(self.folder, "x.png"))
            self.assertEqual(result.returncode, 0, result.stderr)
            report = os.path.join(self.folder, "report-" + name)
            cli = subprocess.run([os.environ["PVG_BIN"], "topology", stack, "--report", report],
                                 capture_output=True, text=True, env=self.env)
            self.assertEqual(cli.returncode, 0, cli.stderr)
            with open(listed) as f:
                studio = json.load(f)["stack_candidates"]
            with open(report) as f:
                expected = json.load(f)["stack_candidates"]
            self.assertGreater(len(studio), 0, name)
            self.assertEqual(len(studio), min(CANDIDATES, len(expected)), name)
            for a, b in zip(studio, expected):
                self.assertEqual(a["components"], b["components"], name)
                self.assertEqual(a["singular_points"], b["singular_points"], name)
                self.assertAlmostEqual(a["objective"], b["objective"], 3, name)
                self.assertEqual(len(a["ranks"]), len(b["ranks"]), name)

    def test_choose_past_the_candidates_exits_2(self):
        self.assertIn("candidate", self.assert_fails("--contours", STACK, "--choose", "99"))


if __name__ == "__main__":
    unittest.main()
