# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: pvg-studio's volume catcher replays a stroke around the brain of the default head.

  pvg-studio --workflow catcher --stroke Data/Strokes/head-brain-left.json --screenshot OUT.png
             --size 1000x700

must show the caught region in red over the brain (inside the stroke, as the stroke's camera
puts it in the view) and the catcher's panel beside the view; without a stroke nothing is red;
a bad stroke file, or a stroke that misses the volume, exits 2 with one line on stderr.

Run with /usr/bin/python3 under an X server (xvfb-run -a); the binary comes from PVG_STUDIO_BIN,
the stroke from PVG_CATCHER_STROKE (default Data/Strokes/head-brain-left.json; skipped when
absent). Reads PNGs with vtkmodules (never `import vtk`, which maps Debian's Qt5 VTK support in).
"""
import json
import os
import unittest

import numpy as np
from pvg_e2e import HEAD_NAME, StudioTestCase, find_head, read_png

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STROKE = os.environ.get("PVG_CATCHER_STROKE") or os.path.join(
    SOURCE, "Data", "Strokes", "head-brain-left.json")
BACKGROUND = np.array([28, 31, 38])  # the studio view's background, 0.11 0.12 0.15
WIDTH, HEIGHT = 1000, 700


def red_mask(pixels):
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    return (r > 150) & (g < 0.5 * r) & (b < 0.5 * r)


def view_rect(pixels):
    """(left, top, right, bottom), inclusive, of the view: where its background shows."""
    background = np.abs(pixels - BACKGROUND).sum(axis=2) < 6
    ys, xs = np.nonzero(background)
    return xs.min(), ys.min(), xs.max(), ys.max()


class StudioCatcherTest(StudioTestCase):
    folder_prefix = "studio-catcher-"

    def setUp(self):
        super().setUp()
        if find_head() is None:
            self.skipTest(f"no {HEAD_NAME}: install insighttoolkit5-examples or set PVG_DATA_PATH")

    def screenshot(self, name, *args):
        out = os.path.join(self.folder, name)
        result = self.run_studio("--workflow", "catcher", *args, "--screenshot", out,
                                 "--size", f"{WIDTH}x{HEIGHT}")
        self.assertEqual(result.returncode, 0, result.stderr)
        pixels = read_png(out)
        self.assertEqual(pixels.shape[:2], (HEIGHT, WIDTH))
        return pixels

    def test_stroke_catches_the_brain_in_red(self):
        if not os.path.isfile(STROKE):
            self.skipTest(f"no stroke file {STROKE} (set PVG_CATCHER_STROKE)")
        pixels = self.screenshot("brain.png", "--stroke", STROKE)
        left, top, right, bottom = view_rect(pixels)

        # The panel: a light Qt panel right of the view, with text on it.
        self.assertLess(right, 0.8 * WIDTH, "the view leaves room for the catcher's panel")
        panel = pixels[top + 20:bottom - 20, right + 12:WIDTH - 4]
        self.assertGreater(panel.mean(), 170, "the panel is a light Qt panel, not the view")
        self.assertGreater(panel.std(), 20, "the panel shows text and controls")

        # Where the stroke lies in the view: its camera's vertical extent fills the view's height.
        with open(STROKE) as f:
            stroke = json.load(f)
        width, height = stroke["camera"]["window_size"]
        points = np.array(stroke["points"], dtype=float)
        scale = (bottom - top + 1) / height
        cx, cy = (left + right + 1) / 2, (top + bottom + 1) / 2
        xs = cx + (points[:, 0] - width / 2) * scale
        ys = cy - (points[:, 1] - height / 2) * scale  # display y is up, rows go down
        x0, x1, y0, y1 = xs.min(), xs.max(), ys.min(), ys.max()

        red = red_mask(pixels)
        red[:, right + 1:] = False  # the view only
        total = red.sum()
        self.assertGreater(total, 5000, "a red region is drawn over the head")
        margin_x, margin_y = 0.05 * (x1 - x0), 0.05 * (y1 - y0)
        inside = red[int(y0 - margin_y):int(y1 + margin_y) + 1,
                     int(x0 - margin_x):int(x1 + margin_x) + 1].sum()
        self.assertGreater(inside / total, 0.97, "the red region lies inside the stroke")
        box = red[int(y0):int(y1) + 1, int(x0):int(x1) + 1]
        self.assertGreater(box.mean(), 0.3, "the red region fills much of the stroke's box")

    def test_no_stroke_no_red(self):
        pixels = self.screenshot("plain.png")
        left, top, right, bottom = view_rect(pixels)
        red = red_mask(pixels)[top:bottom + 1, left:right + 1]
        self.assertLess(red.mean(), 0.002, "nothing is caught before a stroke")

    def test_bad_stroke_file_exits_2(self):
        bad = os.path.join(self.folder, "broken-stroke.json")
        with open(bad, "w") as f:
            f.write('{"camera": {"position": [0, 0, 1]}, "points": [[1, 2]')
        out = os.path.join(self.folder, "bad.png")
        result = self.run_studio("--stroke", bad, "--screenshot", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = [line for line in result.stderr.splitlines() if line.strip()]
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn("broken-stroke.json", lines[0])
        self.assertFalse(os.path.exists(out), "no PNG for a bad stroke")

    def test_stroke_missing_the_volume_exits_2(self):
        if not os.path.isfile(STROKE):
            self.skipTest(f"no stroke file {STROKE} (set PVG_CATCHER_STROKE)")
        with open(STROKE) as f:
            stroke = json.load(f)
        # The same camera, a small loop in the window's corner, far off the head.
        stroke["points"] = [[10 + 8 * np.cos(a), 10 + 8 * np.sin(a)]
                            for a in np.linspace(0, -2 * np.pi, 24, endpoint=False)]
        miss = os.path.join(self.folder, "miss.json")
        with open(miss, "w") as f:
            json.dump(stroke, f)
        out = os.path.join(self.folder, "miss.png")
        result = self.run_studio("--stroke", miss, "--screenshot", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = [line for line in result.stderr.splitlines() if line.strip()]
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertFalse(os.path.exists(out))

    def test_inspect_with_stroke_is_refused(self):
        out = os.path.join(self.folder, "inspect.png")
        result = self.run_studio("--workflow", "inspect", "--stroke", "x.json",
                                 "--screenshot", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(len([l for l in result.stderr.splitlines() if l.strip()]), 1)


if __name__ == "__main__":
    unittest.main()
