# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: pvg-studio --screenshot renders the default head inside the studio window.

Run with /usr/bin/python3 under an X server (xvfb-run -a); the binary comes from PVG_STUDIO_BIN.
Reads PNGs with vtkmodules (never `import vtk`, which would map Debian's Qt5 VTK support in).
"""
import os
import unittest

import numpy as np
from pvg_e2e import HEAD_NAME, StudioTestCase, find_head, read_png


class StudioScreenshotTest(StudioTestCase):
    folder_prefix = "studio-"

    def setUp(self):
        super().setUp()

    def test_default_head_screenshot(self):
        if find_head() is None:
            self.skipTest(f"no {HEAD_NAME}: install insighttoolkit5-examples or set PVG_DATA_PATH")
        out = os.path.join(self.folder, "out.png")
        result = self.run_studio("--screenshot", out, "--size", "900x700")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.isfile(out))
        leftovers = [n for n in os.listdir(self.folder) if n != "out.png"]
        self.assertEqual(leftovers, [], "the temporary file was renamed, not left behind")

        pixels = read_png(out)
        height, width, _ = pixels.shape
        self.assertEqual((width, height), (900, 700), "the whole window, at --size")

        # The view fills the window between the menu bar and the status bar; its background is
        # the colour of the view's corner area (well below the menu bar).
        background = pixels[int(0.15 * height), int(0.05 * width)]
        centre = pixels[int(0.3 * height):int(0.7 * height), int(0.3 * width):int(0.7 * width)]
        differs = np.abs(centre - background).sum(axis=2) > 60
        r, g, b = centre[..., 0], centre[..., 1], centre[..., 2]
        skin = differs & (r > 90) & (r > g) & (g > b) & (r - b > 40)
        self.assertGreater(differs.mean(), 0.2,
                           f"the head covers the centre of the view (background {background})")
        self.assertGreater(skin.mean(), 0.15, "the head is drawn in skin tones (mri-head preset)")

        # Window chrome: the menu bar at the top is not the view's background.
        menu = pixels[2:16, :, :]
        menu_differs = np.abs(menu - background).sum(axis=2) > 60
        self.assertGreater(menu_differs.mean(), 0.5, "the menu bar is in the screenshot")

    def test_bad_file_exits_2(self):
        bad = os.path.join(self.folder, "broken.nii.gz")
        with open(bad, "wb") as f:
            f.write(b"this is not a NIfTI volume\n")
        out = os.path.join(self.folder, "bad.png")
        result = self.run_studio(bad, "--screenshot", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = [line for line in result.stderr.splitlines() if line.strip()]
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn("broken.nii.gz", lines[0])
        self.assertFalse(os.path.exists(out), "no PNG for a bad file")
        self.assertEqual(sorted(os.listdir(self.folder)), ["broken.nii.gz"], "no temporary left")

    def test_bad_option_exits_2(self):
        out = os.path.join(self.folder, "opt.png")
        result = self.run_studio("--view", "sideways", "--screenshot", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = [line for line in result.stderr.splitlines() if line.strip()]
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn("sideways", lines[0])
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
