#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""Synthesizes with PVG's filters and draws the result (the documentation's kiwi pictures):
an exemplar PNG read by VTK, vtkPVGDistortedSynthesis with a CURVES.json, the output ISI drawn
as its triangulated alpha shape with per-point colour (appendix A's rendering), written as PNG.
Needs an X server (run under xvfb-run). Usage:
  render-isi.py EXEMPLAR.png CURVES.json WIDTH HEIGHT SEED OUT.png"""
import sys

from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL back end)

import pvg


def main(exemplar, curves, width, height, seed, out):
    reader = vtkPNGReader()
    reader.SetFileName(exemplar)
    synthesis = pvg.vtkPVGDistortedSynthesis()
    synthesis.SetInputConnection(reader.GetOutputPort())
    synthesis.SetOutputSize(width, height)
    synthesis.SetSeed(seed)
    with open(curves) as f:
        synthesis.SetCurvesJson(f.read())
    synthesis.Update()
    if synthesis.GetErrorMessage():
        sys.exit(synthesis.GetErrorMessage())
    isi = synthesis.GetOutput()
    print(f"{isi.GetNumberOfPoints()} points, {isi.GetNumberOfPolys()} triangles")
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(isi)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("Colors")
    mapper.SetColorModeToDirectScalars()
    mapper.ScalarVisibilityOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().LightingOff()
    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(1, 1, 1)
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    # ISI pixels: x right, y down; the view looks down -z with y pointing down the screen.
    camera.SetFocalPoint(width / 2, height / 2, 0)
    camera.SetPosition(width / 2, height / 2, -1000)
    camera.SetViewUp(0, -1, 0)
    camera.SetParallelScale(height / 2)
    renderer.ResetCameraClippingRange()
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    if len(sys.argv) != 7:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5]),
         sys.argv[6])
