# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: the studio's autosaved session survives a kill (issue 10, "no lost work").

pvg-studio runs interactively on the default head with a stroke around the brain
(Data/Strokes/head-brain-left.json); once it has autosaved (session-<pid>.json in
PVG_STUDIO_STATE_DIR) it is killed with SIGKILL. A second start with --restore --screenshot
must show the caught region in red, as a direct run of the stroke does; without a session,
--restore exits 2 with one line. Run under an X server (xvfb-run -a).
"""
import glob
import json
import os
import signal
import subprocess
import time
import unittest

from pvg_e2e import HEAD_NAME, StudioTestCase, find_head, read_png

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STROKE = os.path.join(SOURCE, "Data", "Strokes", "head-brain-left.json")


def red_pixels(pixels):
    r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
    return int(((r > 150) & (g < 0.5 * r) & (b < 0.5 * r)).sum())


class StudioSessionTest(StudioTestCase):
    folder_prefix = "studio-session-"

    def setUp(self):
        super().setUp()
        if find_head() is None:
            self.skipTest(f"no {HEAD_NAME}: install insighttoolkit5-examples or set PVG_DATA_PATH")
        self.state = os.path.join(self.folder, "state")
        self.env["PVG_STUDIO_STATE_DIR"] = self.state

    def test_restore_without_a_session_fails_with_one_line(self):
        result = self.run_studio("--restore", "--screenshot", os.path.join(self.folder, "x.png"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("no session to restore", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)

    def test_restore_with_a_file_fails_with_one_line(self):
        out = os.path.join(self.folder, "x.png")
        result = self.run_studio("--restore", find_head(), "--screenshot", out)
        self.assertEqual(result.returncode, 2)
        self.assertIn("--restore", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(os.path.exists(out))

    def test_a_broken_session_is_refused_by_restore(self):
        os.makedirs(self.state)
        broken = os.path.join(self.state, "session-999999999.json")  # no such process
        with open(broken, "w") as f:
            f.write('{"format": "something else"}')
        out = os.path.join(self.folder, "x.png")
        result = self.run_studio("--restore", "--screenshot", out)
        self.assertEqual(result.returncode, 2)
        self.assertIn("not a pvg-studio session", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(os.path.exists(out))

    def test_a_killed_catch_is_restored(self):
        if not os.path.isfile(STROKE):
            self.skipTest(f"no stroke file {STROKE}")
        process = subprocess.Popen([self.binary, "--stroke", STROKE, "--size", "1000x700"],
                                   env=self.env, stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL)
        session = os.path.join(self.state, f"session-{process.pid}.json")
        try:
            deadline = time.time() + 120
            while not os.path.isfile(session) and time.time() < deadline:
                self.assertIsNone(process.poll(), "the studio ended before autosaving")
                time.sleep(0.5)
            self.assertTrue(os.path.isfile(session), "no autosave within 120 s")
        finally:
            process.send_signal(signal.SIGKILL)
            process.wait()
        with open(session) as f:
            saved = json.load(f)
        self.assertEqual(saved["format"], "pvg-studio-session")
        self.assertTrue(saved["file"].endswith(HEAD_NAME))
        strokes = saved["workflows"]["catcher"]["strokes"]
        self.assertEqual(len(strokes), 1)
        self.assertIn("camera", json.dumps(strokes[0]["stroke"]).lower())

        out = os.path.join(self.folder, "restored.png")
        result = self.run_studio("--restore", "--screenshot", out, "--size", "1000x700")
        self.assertEqual(result.returncode, 0, result.stderr)
        restored = red_pixels(read_png(out))
        plain = os.path.join(self.folder, "plain.png")
        result = self.run_studio("--screenshot", plain, "--size", "1000x700")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertGreater(restored, 2000, "the restored catch shows no red region")
        self.assertLess(red_pixels(read_png(plain)), restored / 20, "red without a session")
        # A screenshot run restores without adopting: the file stays for a real restore.
        self.assertEqual(glob.glob(os.path.join(self.state, "session-*.json")), [session])


if __name__ == "__main__":
    unittest.main()
