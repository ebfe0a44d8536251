# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: the studio driven by synthesized mouse events reports its times (issue 10).

pvg-studio --measure-responsiveness replays the stroke around the brain
(Data/Strokes/head-brain-left.json) on the default head as Qt mouse events 20 ms apart, then
turns the camera with a right-button drag, and writes what it timed as JSON. This is a
benchmark, not a timed assertion: the times depend on the machine and its load, so the test
asserts only what cannot be noise (every move reached the view and became a stroke point, the
catch's result appeared, the JSON holds every figure); the figures go to
Documentation/benchmarks.md. Bad options exit 2 with one line and write nothing.
Run under an X server (xvfb-run -a).
"""
import json
import os
import unittest

from pvg_e2e import HEAD_NAME, StudioTestCase, find_head

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STROKE = os.path.join(SOURCE, "Data", "Strokes", "head-brain-left.json")


class StudioResponsivenessTest(StudioTestCase):
    folder_prefix = "studio-measure-"

    def test_a_replayed_stroke_is_timed_and_loses_no_move(self):
        if find_head() is None:
            self.skipTest(f"no {HEAD_NAME}: install insighttoolkit5-examples or set PVG_DATA_PATH")
        out = os.path.join(self.folder, "times.json")
        result = self.run_studio("--measure-responsiveness", out, "--stroke", STROKE)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(out) as f:
            times = json.load(f)
        print(json.dumps(times, indent=1))  # the figures, in the test's log

        self.assertEqual(times["window"], [1100, 800])
        for key in ("before_main_ms", "qt_and_window_ms", "read_ms", "volume_setup_ms",
                    "first_render_ms", "first_frame_ms", "first_frame_since_process_start_ms"):
            self.assertGreaterEqual(times["startup"][key], 0.0, key)
        self.assertGreater(times["startup"]["first_frame_ms"], times["startup"]["opened_ms"])

        stroke = times["stroke"]
        self.assertGreater(stroke["moves_sent"], 200)  # the stroke's 310 points, 2 px apart
        self.assertEqual(stroke["moves_received"], stroke["moves_sent"])
        self.assertEqual(stroke["points_recorded"], stroke["moves_sent"] + 1)  # + the press
        self.assertGreaterEqual(stroke["moves_shown"], 1)
        for key in ("due_to_painted", "due_to_delivered", "view_renders_while_drawing"):
            self.assertIn("count", stroke[key], key)
        self.assertIn("median_ms", stroke["due_to_painted"])

        release = times["release"]
        self.assertTrue(release["shown"])
        self.assertRegex(release["status"], r"^Caught \d+ voxels")
        for key in ("release_to_result_ms", "release_handler_ms", "catch_ms",
                    "result_render_ms"):
            self.assertGreaterEqual(release[key], 0.0, key)

        rotation = times["rotation"]
        self.assertEqual(rotation["moves"], 15)
        self.assertGreaterEqual(rotation["interactive_renders"]["count"], 1)
        self.assertGreater(rotation["still_render_ms"], 0.0)
        self.assertGreater(times["reference_render_ms"], 0.0)

    def test_bad_options_exit_2_with_one_line(self):
        out = os.path.join(self.folder, "times.txt")
        result = self.run_studio("--measure-responsiveness", out)
        self.assertEqual(result.returncode, 2)
        self.assertIn("must name a .json file", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        missing = os.path.join(self.folder, "no-such-folder", "times.json")
        result = self.run_studio("--measure-responsiveness", missing)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        broken = os.path.join(self.folder, "broken.json")
        with open(broken, "w") as f:
            f.write("{")
        result = self.run_studio("--measure-responsiveness", os.path.join(self.folder, "t.json"),
                                 "--stroke", broken)
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.folder, "t.json")))
        result = self.run_studio("--measure-responsiveness", os.path.join(self.folder, "t.json"),
                                 "--screenshot", os.path.join(self.folder, "x.png"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("--screenshot", result.stderr)


if __name__ == "__main__":
    unittest.main()
