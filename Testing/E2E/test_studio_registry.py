# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: studio workflows register themselves; a test-only workflow opens like the others.

pvg-studio-test is pvg-studio linked with one more source file,
Applications/Studio/Testing/pvgStudioTestWorkflow.cxx, which registers a workflow "test-cube"
(a cube in its --cube-colour, a panel). Nothing else of the studio names it: the test checks
that it is in --help, that `--workflow test-cube --screenshot` shows it, that its option is
checked and selects it, and that the real studio does not know it.

Run with /usr/bin/python3 under an X server (xvfb-run -a); the binaries come from
PVG_STUDIO_BIN (pvg-studio-test lies beside it).
"""
import os
import unittest

import numpy as np
from pvg_e2e import StudioTestCase, read_png


class StudioRegistryTest(StudioTestCase):
    folder_prefix = "studio-registry-"

    def setUp(self):
        super().setUp()
        self.test_binary = os.path.join(os.path.dirname(self.binary), "pvg-studio-test")
        if not os.path.exists(self.test_binary):
            self.skipTest(f"no {self.test_binary} (configure with PVG_BUILD_TESTING)")

    def run_test_studio(self, *args):
        binary, self.binary = self.binary, self.test_binary
        try:
            return self.run_studio(*args)
        finally:
            self.binary = binary

    def one_line_failure(self, result):
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = [line for line in result.stderr.splitlines() if line.strip()]
        self.assertEqual(len(lines), 1, result.stderr)
        return lines[0]

    def test_help_lists_the_registered_workflows(self):
        studio = self.run_studio("--help")
        self.assertEqual(studio.returncode, 0, studio.stderr)
        for text in ("--workflow catcher", "--workflow topology", "--workflow sketch",
                     "--workflow inspect", "--stroke FILE", "--contours FILE", "--choose I",
                     "--script FILE", "--save-script OUT"):
            self.assertIn(text, studio.stdout)
        self.assertNotIn("test-cube", studio.stdout)
        test = self.run_test_studio("--help")
        self.assertEqual(test.returncode, 0, test.stderr)
        self.assertIn("--workflow test-cube", test.stdout)
        self.assertIn("--cube-colour NAME", test.stdout)
        # The registry orders the menu: Inspect first, the test workflow (order 1000) last.
        self.assertLess(test.stdout.index("--workflow inspect"),
                        test.stdout.index("--workflow catcher"))
        self.assertLess(test.stdout.index("--workflow sketch"),
                        test.stdout.index("--workflow test-cube"))

    def test_registered_workflow_opens_with_screenshot(self):
        out = os.path.join(self.folder, "cube.png")
        result = self.run_test_studio("--workflow", "test-cube", "--cube-colour", "lime",
                                      "--size", "800x600", "--screenshot", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        pixels = read_png(out)
        height, width, _ = pixels.shape
        self.assertEqual((width, height), (800, 600))
        r, g, b = pixels[..., 0], pixels[..., 1], pixels[..., 2]
        lime = (g > 200) & (r < 60) & (b < 60)
        self.assertGreater(lime.mean(), 0.03, "the cube is drawn in its --cube-colour")
        # The cube lies left of the dock: the panel takes the right part of the window.
        columns = np.nonzero(lime.any(axis=0))[0]
        self.assertLess(columns.max(), 0.8 * width, "the panel is docked right of the view")

    def test_option_selects_its_workflow(self):
        out = os.path.join(self.folder, "implied.png")
        result = self.run_test_studio("--cube-colour", "red", "--size", "600x450",
                                      "--screenshot", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        pixels = read_png(out)
        red = (pixels[..., 0] > 200) & (pixels[..., 1] < 60) & (pixels[..., 2] < 60)
        self.assertGreater(red.mean(), 0.03, "--cube-colour alone opens the test workflow")

    def test_bad_option_value_exits_2(self):
        out = os.path.join(self.folder, "bad.png")
        line = self.one_line_failure(self.run_test_studio(
            "--workflow", "test-cube", "--cube-colour", "notacolour", "--screenshot", out))
        self.assertIn("--cube-colour", line)
        self.assertIn("notacolour", line)
        self.assertFalse(os.path.exists(out))

    def test_options_of_two_workflows_are_refused(self):
        out = os.path.join(self.folder, "two.png")
        line = self.one_line_failure(self.run_test_studio(
            "--cube-colour", "red", "--stroke", "x.json", "--screenshot", out))
        self.assertIn("different workflows", line)
        line = self.one_line_failure(self.run_test_studio(
            "--workflow", "sketch", "--cube-colour", "red", "--screenshot", out))
        self.assertIn("--workflow test-cube", line)
        self.assertFalse(os.path.exists(out))

    def test_real_studio_does_not_know_the_test_workflow(self):
        out = os.path.join(self.folder, "unknown.png")
        line = self.one_line_failure(self.run_studio("--workflow", "test-cube",
                                                     "--screenshot", out))
        self.assertIn("test-cube", line)
        self.assertIn("catcher", line, "the message lists the registered workflows")
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
