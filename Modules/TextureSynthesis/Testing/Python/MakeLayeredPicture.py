# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""Not a test: makes Documentation/images/texture-synthesis-layered.png, layered synthesis with
vtkPVGTextureSynthesis from Python. The reference is gimp-data's Stone/granite1 tinted in 10
depth bands (depth 0 at the top to 1 at the bottom, its control map a linear ramp); the target's
control map grows from the centre outwards, so the bands must turn into rings.

    build/bin/pvgpython Modules/TextureSynthesis/Testing/Python/MakeLayeredPicture.py OUT.png
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGWriter

import pvg

BANDS = np.array([[230, 25, 75], [60, 180, 75], [255, 225, 25], [0, 130, 200], [245, 130, 48],
                  [145, 30, 180], [70, 240, 240], [240, 50, 230], [128, 128, 0], [0, 0, 128]], float)


def image(array):
    """A vtkImageData from an (ny, nx[, c]) array, row 0 at VTK's bottom."""
    ny, nx = array.shape[:2]
    data = vtkImageData()
    data.SetDimensions(nx, ny, 1)
    flat = array.reshape(nx * ny, -1) if array.ndim == 3 else array.reshape(-1)
    data.GetPointData().SetScalars(numpy_to_vtk(np.ascontiguousarray(flat), deep=1))
    return data


reader = pvg.vtkPVGGimpPatternReader()
reader.SetFileName("/usr/share/gimp/2.0/patterns/Stone/granite1.pat")
reader.Update()
nx, ny, _ = reader.GetOutput().GetDimensions()
granite = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars()).reshape(ny, nx).astype(float)
h, w = 120, 100
tile = np.tile(granite, (2, 1))[:h, :w]
depth = (np.arange(h)[::-1, None] + 0.5) / h * np.ones((1, w))  # VTK row 0 is the bottom: depth 1
band = np.minimum(9, (depth * 10).astype(int))
reference = np.round(BANDS[band] * (0.6 + 0.4 * tile[..., None] / 255.0)).astype(np.uint8)

size = 300
yy, xx = np.mgrid[0:size, 0:size]
target = np.minimum(1.0, np.hypot(xx - size / 2, yy - size / 2) / (size / 2)).astype(np.float32)

synthesis = pvg.vtkPVGTextureSynthesis()
synthesis.SetInputData(image(reference))
synthesis.SetReferenceControlData(image(depth.astype(np.float32)))
synthesis.SetTargetControlData(image(target))
synthesis.SetSeed(1)
synthesis.Update()
assert synthesis.GetErrorMessage() == "", synthesis.GetErrorMessage()
result = vtk_to_numpy(synthesis.GetOutput().GetPointData().GetArray("Colors")).reshape(size, size, 3)

canvas = np.full((size, w + 8 + size, 3), 255, np.uint8)
canvas[size - h:, :w] = reference  # tops aligned (VTK rows run bottom-up)
canvas[:, w + 8:] = result
writer = vtkPNGWriter()
writer.SetInputData(image(canvas))
writer.SetFileName(sys.argv[1])
writer.Write()
