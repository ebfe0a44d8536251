#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""Cuts an illustration model with PVG's vtkPVGIllustrationSection and writes the section's
colours as PNG (the documentation's pixel and patch sections side by side). Pixels outside the
model are white. Usage: render-section.py MODEL.json STROKE.json PIXEL_SIZE OUT.png"""
import sys

from vtkmodules.vtkIOImage import vtkPNGWriter

import pvg


def main(model, stroke_path, pixel, out):
    stroke = pvg.vtkPVGStroke()
    with open(stroke_path) as f:
        if not stroke.SetFromJSON(f.read()):
            sys.exit(f"{stroke_path}: not a stroke")
    section = pvg.vtkPVGIllustrationSection()
    section.SetModelFileName(model)
    section.SetStroke(stroke)
    section.SetPixelSize(pixel)
    section.Update()
    if section.GetErrorMessage():
        sys.exit(section.GetErrorMessage())
    image = section.GetOutput()
    colour = image.GetPointData().GetArray("Colour")
    region = image.GetPointData().GetArray("Region")
    for i in range(image.GetNumberOfPoints()):
        if region.GetTuple1(i) < 0:
            colour.SetTuple3(i, 255, 255, 255)
    image.GetPointData().SetScalars(colour)
    writer = vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputData(image)
    writer.Write()
    w, h, _ = image.GetDimensions()
    print(f"{w}x{h} section written to {out}")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4])
