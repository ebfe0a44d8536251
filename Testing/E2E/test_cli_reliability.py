# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""End to end: nothing crashes, nothing is lost (issue 9).

Every bad input of the fault campaign's kinds ends quickly with exit 2 and one line on stderr,
and leaves every input and existing output as it was: outputs naming an input are refused
before work starts, a full disk (a file-size limit with SIGXFSZ ignored) commits nothing, and
temporaries of a dead process are removed on the next run in that folder.

Run by CTest (e2e.cli.reliability) with PVG_BIN, PVG_SOURCE_DIR and PVG_TEST_TMP set.
"""
import hashlib
import json
import os
import resource
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

PVG = os.environ.get("PVG_BIN", "pvg")
SOURCE = os.environ.get("PVG_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
STROKE = os.path.join(SOURCE, "Data", "Strokes", "head-brain-left.json")
SCRIPT = os.path.join(SOURCE, "Data", "Sketch", "torus.json")
PRESET = os.path.join(SOURCE, "Data", "Presets", "grey-ramp.json")
# Acceptance: a bad input ends within 20 s.
LIMIT_S = 20


def run(*args, file_limit=None):
    def limit():
        if file_limit is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (file_limit, file_limit))
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    start = time.monotonic()
    result = subprocess.run([PVG, *args], capture_output=True, text=True, timeout=120, preexec_fn=limit)
    result.seconds = time.monotonic() - start
    return result


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def small_volume(path):
    """A 24^3 unsigned char ball written with vtkmodules (not PVG's own writer)."""
    from vtkmodules.vtkImagingSources import vtkImageEllipsoidSource
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    ball = vtkImageEllipsoidSource()
    ball.SetWholeExtent(0, 23, 0, 23, 0, 23)
    ball.SetCenter(12, 12, 12)
    ball.SetRadius(8, 8, 8)
    ball.SetInValue(200)
    ball.SetOutValue(10)
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(ball.GetOutputPort())
    writer.Write()


class ReliabilityTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        base = os.environ.get("PVG_TEST_TMP") or tempfile.gettempdir()
        cls.tmp = os.path.join(base, "e2e-cli-reliability")
        shutil.rmtree(cls.tmp, ignore_errors=True)
        os.makedirs(cls.tmp)
        cls.volume = os.path.join(cls.tmp, "ball.vti")
        small_volume(cls.volume)
        with open(STROKE) as f:
            cls.stroke = json.load(f)

    def out(self, name):
        return os.path.join(self.tmp, name)

    def write(self, name, text):
        path = self.out(name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def assert_bad(self, args, needle, **kwargs):
        """Exit 2, one line naming the problem, within the time limit; no new file anywhere."""
        before = set(os.listdir(self.tmp))
        result = run(*args, **kwargs)
        if os.environ.get("PVG_E2E_TIMES"):
            print(f"{result.seconds:6.2f} s  {' '.join(args[:1])} {needle}")
        self.assertEqual(result.returncode, 2, f"{args}: {result.stderr}")
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn(needle, lines[0])
        self.assertLess(result.seconds, LIMIT_S)
        self.assertEqual(set(os.listdir(self.tmp)), before, "nothing written, no temporary left")
        return lines[0]

    def stroke_with(self, name, **changes):
        stroke = json.loads(json.dumps(self.stroke))
        for key, value in changes.items():
            if key.startswith("camera_"):
                stroke["camera"][key[len("camera_"):]] = value
            else:
                stroke[key] = value
        return self.write(name, json.dumps(stroke))

    def test_outputs_naming_an_input_are_refused(self):
        volume = self.out("vol.nii.gz")
        shutil.copy(self.volume, self.out("vol.vti"))
        with open(volume, "wb") as f:
            f.write(b"not read: refused before")
        keep = digest(volume)
        self.assert_bad(["catch", volume, "--stroke", STROKE, "--mask", volume], "input")
        stroke = shutil.copy(STROKE, self.out("stroke.json"))
        stroke_digest = digest(stroke)
        self.assert_bad(["catch", self.out("vol.vti"), "--stroke", stroke, "--report", stroke], "input")
        # The same file under another name (a hard link) is the same file.
        os.link(stroke, self.out("alias.json"))
        self.assert_bad(["catch", self.out("vol.vti"), "--stroke", stroke, "--report", self.out("alias.json")], "input")
        os.remove(self.out("alias.json"))
        self.assert_bad(["render", self.out("vol.vti"), "--png", self.out("vol.vti")], "PNG")
        self.assert_bad(["catch", self.out("vol.vti"), "--stroke", stroke, "--mask", self.out("m.png")], "volume")
        self.assert_bad(["catch", self.out("vol.vti"), "--stroke", stroke, "--mask", self.out("m.nii"),
                         "--report", self.out("m.nii")], "JSON")
        self.assertEqual(digest(volume), keep)
        self.assertEqual(digest(stroke), stroke_digest)

    def test_json_numbers_beyond_range(self):
        huge = self.write("huge.json", self.stroke_text_with_number("1e999"))
        self.assert_bad(["catch", self.volume, "--stroke", huge], "not valid JSON")
        wide = self.stroke_with("wide.json", camera_window_size=[65536, 600])
        self.assert_bad(["catch", self.volume, "--stroke", wide], "window_size")
        wrapped = self.stroke_with("wrapped.json", camera_window_size=[4294967360, 600])
        self.assert_bad(["catch", self.volume, "--stroke", wrapped], "window_size")
        with open(SCRIPT) as f:
            script = json.load(f)
        script["size"] = 4294967360
        self.assert_bad(["sketch", self.write("size.json", json.dumps(script))], "size")
        camera = dict(self.stroke["camera"], view_angle=float("inf"))
        text = json.dumps(camera).replace("Infinity", "1e999")
        self.assert_bad(["render", self.volume, "--camera", self.write("camera.json", text), "--png",
                         self.out("c.png")], "not valid JSON")

    def stroke_text_with_number(self, number):
        text = json.dumps(self.stroke)
        first = self.stroke["points"][0]
        return text.replace(json.dumps(first), f"[{number}, {first[1]}]", 1)

    def test_runaways_end_quickly(self):
        far = self.stroke_with("far.json", points=[[10, 10], [1e16, 20], [30, 300]])
        self.assert_bad(["catch", self.volume, "--stroke", far], "points[1][0]")
        scale = self.stroke_with("scale.json", camera_parallel_projection=True, camera_parallel_scale=1e300)
        self.assert_bad(["catch", self.volume, "--stroke", scale], "parallel_scale")
        # A pixel far larger than the volume, within every bound: the sweep lattice refuses
        # before it resamples the stroke.
        tiny = self.stroke_with("tiny.json", camera_parallel_projection=True, camera_parallel_scale=1e12)
        self.assert_bad(["catch", self.volume, "--stroke", tiny], "sweep lattice")
        with open(PRESET) as f:
            preset = json.load(f)
        preset = preset[0] if isinstance(preset, list) else preset
        preset["RGBPoints"] = [v for i in range(200000) for v in (i, 0.5, 0.5, 0.5)]
        self.assert_bad(["render", self.volume, "--tf", self.write("preset.json", json.dumps(preset)),
                         "--png", self.out("p.png")], "4096")

    def test_corrupt_meshes_and_volumes(self):
        obj = self.write("missing.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
        self.assert_bad(["info", obj], "vertex 7")
        self.assert_bad(["render", self.volume, "--surface", obj, "--png", self.out("s.png")], "vertex 7")
        ply = self.write("huge.ply", "ply\nformat ascii 1.0\nelement vertex 2000000000\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\n0 0 0\n")
        self.assert_bad(["info", ply], "truncated PLY")
        slc = self.write("huge.slc", "11111\n1000 1000 1000 8\n1 1 1\n1 6 0 1\n0 0 X")
        self.assert_bad(["info", slc], "huge.slc")
        vti = self.out("inverted.vti")
        with open(self.volume) as f:
            text = f.read()
        with open(vti, "w") as f:
            f.write(text.replace('"0 23 0 23 0 23"', '"0 -14 0 23 0 23"'))
        self.assert_bad(["info", vti], "extent")

    def test_full_disk_commits_nothing(self):
        """Under a 40 kB file-size limit the surface cannot be written: no output appears, the
        report (small enough) included, an existing report is left as it was, and no
        temporary remains."""
        report = self.write("full-report.json", "precious")
        surface = self.out("full.vtp")
        self.assert_bad(["sketch", SCRIPT, "--surface", surface, "--report", report], "full.vtp",
                        file_limit=40000)
        with open(report) as f:
            self.assertEqual(f.read(), "precious")
        os.remove(report)

    def test_stale_temporaries_are_removed(self):
        child = subprocess.Popen(["true"])
        child.wait()
        stale = self.out(f".old.pvg-tmp-{child.pid}-0.vtp")
        with open(stale, "w") as f:
            f.write("left by a killed run")
        report = self.out("fresh.json")
        result = run("sketch", SCRIPT, "--report", report)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.exists(report))
        self.assertFalse(os.path.exists(stale))
        os.remove(report)

    def test_python_survives_a_huge_number(self):
        pvgpython = os.path.join(os.path.dirname(PVG), "pvgpython")
        if not os.path.exists(pvgpython):
            self.skipTest("pvgpython not built")
        code = ("import pvg, sys\n"
                "s = pvg.vtkPVGStroke()\n"
                "s.GlobalWarningDisplayOff()\n"
                "ok = s.SetFromJSON(sys.stdin.read())\n"
                "print('ok' if ok else 'refused: ' + s.GetErrorMessage())\n")
        result = subprocess.run([pvgpython, "-c", code], input=self.stroke_text_with_number("1e999"),
                                capture_output=True, text=True, timeout=120)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("refused: stroke: not valid JSON", result.stdout)


if __name__ == "__main__":
    unittest.main()
