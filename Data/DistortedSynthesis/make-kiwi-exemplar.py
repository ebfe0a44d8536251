#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""Writes a kiwi-like exemplar for the kiwi constraint (dissertation, figure A.6): a 160x64
strip whose top rows are the brown skin, then green flesh with lighter streaks running down
(they become radial when the rows follow two circles), a row of dark seeds, and the pale core
at the bottom. Deterministic (seeded). Usage: make-kiwi-exemplar.py OUT.png"""
import random
import sys

from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

W, H = 160, 64


def colour(x, y, streak, seeds, rng):
    if y < 5:  # skin
        return (92 + rng.randint(-8, 8), 64 + rng.randint(-6, 6), 30 + rng.randint(-5, 5))
    if y >= 48:  # core, pale towards the bottom
        t = (y - 48) / 15.0
        return (int(214 + 20 * t), int(222 + 14 * t), int(150 + 40 * t))
    g = 150 + int(40 * streak[x] * (1.0 - abs(y - 26) / 26.0)) + rng.randint(-6, 6)
    base = (70 + g // 6, g, 40)
    for (sx, sy) in seeds:
        if (x - sx) ** 2 + 2.2 * (y - sy) ** 2 <= 4.0:
            return (25, 20, 15)
    return base


def main(path):
    rng = random.Random(7)
    streak = [max(0.0, rng.uniform(-0.6, 1.0)) for _ in range(W)]
    seeds = [(x + rng.uniform(-1.5, 1.5), 42 + rng.uniform(-2.0, 2.0)) for x in range(3, W, 7)]
    pixels = vtkUnsignedCharArray()
    pixels.SetNumberOfComponents(3)
    pixels.SetNumberOfTuples(W * H)
    for y in range(H):
        for x in range(W):
            r, g, b = colour(x, y, streak, seeds, rng)
            # VTK images run bottom-up: row y from the top is VTK row H - 1 - y.
            i = (H - 1 - y) * W + x
            pixels.SetTuple3(i, min(255, max(0, r)), min(255, max(0, g)), min(255, max(0, b)))
    image = vtkImageData()
    image.SetDimensions(W, H, 1)
    image.GetPointData().SetScalars(pixels)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make-kiwi-exemplar.py OUT.png")
    main(sys.argv[1])
