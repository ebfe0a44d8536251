#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the PVG developers
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the seed corpus of PVG's fuzz targets into corpus/ beside this script.

Every seed is made here, small and from scratch (vtkmodules writers or text), so the corpus
holds no copy of any data set. Run once; the seeds are committed. Uses vtkmodules, never
`import vtk`.
"""
import gzip
import json
import os
import struct

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkImagingSources import vtkImageEllipsoidSource
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOImage import vtkMetaImageWriter, vtkNIFTIImageWriter
from vtkmodules.vtkIOLegacy import vtkStructuredPointsWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter, vtkXMLPolyDataWriter

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def put(target, name, data):
    folder = os.path.join(HERE, target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def through(writer, target, name, configure=None):
    folder = os.path.join(HERE, target)
    os.makedirs(folder, exist_ok=True)
    writer.SetFileName(os.path.join(folder, name))
    if configure:
        configure(writer)
    writer.Write()


camera = {"position": [0, 0, 60], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "view_angle": 30,
          "parallel_projection": False, "parallel_scale": 1, "clipping_range": [1, 200],
          "window_size": [64, 48]}
stroke = {"camera": camera, "closed": True, "points": [[10, 10], [50, 12], [40, 40], [12, 36]]}
put("camera", "camera.json", json.dumps(camera))
put("camera", "parallel.json", json.dumps(dict(camera, parallel_projection=True, parallel_scale=20)))
put("stroke", "closed.json", json.dumps(stroke))
put("stroke", "open.json", json.dumps(dict(stroke, closed=False, points=[[1, 2], [30.5, 4e2]])))
# Knife scripts: a click-put knife moved through, and a press-hold-drag orientation with Shift.
press = {"t": 0.0, "type": "press", "button": "left", "x": 310, "y": 240}
moves = [{"t": 0.02 * k, "type": "move", "x": 310 + 4 * k, "y": 240} for k in range(1, 6)]
put("knife-script", "click-move.json", json.dumps({"camera": camera, "events": [
    press, {"t": 0.1, "type": "release", "button": "left", "x": 310, "y": 240},
    dict(press, t=0.5)] + [dict(m, t=m["t"] + 0.5) for m in moves] + [
    {"t": 0.7, "type": "release", "button": "left", "x": 330, "y": 240}]}))
put("knife-script", "hold-drag.json", json.dumps({"camera": camera, "events": [
    dict(press, shift=True), {"t": 0.6, "type": "move", "x": 320, "y": 250, "ctrl": True},
    {"t": 1.9, "type": "release", "button": "left", "x": 420, "y": 236}]}))
# Illustration models over Data/Illustration's meshes (the target resolves files there):
# isotropic, layered inside it, and oriented with arrows.
white = {"name": "white", "mesh": "egg-white.ply",
         "texture": {"type": "isotropic", "image": "gimp:Paper/crinklepaper.pat", "rect": [0, 0, 64, 64]}}
put("illustration-model", "isotropic.json", json.dumps(
    {"format": "pvg-illustration", "version": 1, "regions": [white]}))
put("illustration-model", "layered.json", json.dumps({"format": "pvg-illustration", "version": 1, "regions": [
    white, {"name": "yolk", "mesh": "egg-yolk.ply", "inside_of": "white", "texture": {
        "type": "layered", "image": "data:VisibleWomanHeadSlice.png", "labels": "data:VisibleWomanHeadSlice.png",
        "image_upper": [[28, 128], [71, 157], [114, 128]], "image_lower": [[40, 118], [71, 140], [102, 118]],
        "upper": {"surface": "yolk"}, "lower": {"polyline": [[0, -0.05, -0.12], [0, 0.05, -0.12]]}}}]}))
put("illustration-model", "oriented.json", json.dumps({"format": "pvg-illustration", "version": 1, "regions": [
    {"name": "meat", "mesh": "egg-white.ply", "texture": {
        "type": "oriented", "image": "gimp:Wood/wood2.pat", "rect": [0, 0, 32, 32], "scale": 2,
        "arrows": [{"at": [0, 0, 0], "direction": [0, 0, 1]}, {"at": [0, 0.1, 0], "direction": [1, 0, 0]}]}}]}))
put("contour-stack", "two.json", json.dumps({"slices": [
    {"z": 0, "contours": [[[0, 0], [4, 0], [4, 4], [0, 4]]]},
    {"z": 2, "contours": [[[0, 0], [1, 0], [1, 1]], [[3, 3], [4, 3], [4, 4]]]}]}))
put("sketch-script", "create.json", json.dumps({"size": 32, "operations": [
    {"op": "create", "strokes": [stroke]}, {"op": "cut", "stroke": stroke}, {"op": "undo"}]}))
put("sketch-script", "extrude.json", json.dumps({"operations": [
    {"op": "extrude", "contour": stroke, "silhouette": stroke, "pierce": True, "wall_voxels": 2}]}))
put("preset", "one.json", json.dumps({"Name": "g", "ColorSpace": "RGB", "RGBPoints": [0, 0, 0, 0, 1, 1, 1, 1],
                                     "Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0]}))
put("preset", "list.json", json.dumps([{"Name": "a", "RGBPoints": [0, 1, 0, 0, 5, 0, 0, 1],
                                        "AbsoluteRange": True}]))

# Volumes: a small ball, 6 x 5 x 4.
ball = vtkImageEllipsoidSource()
ball.SetWholeExtent(0, 5, 0, 4, 0, 3)
ball.SetCenter(3, 2, 2)
ball.SetRadius(2, 2, 1.5)
ball.SetInValue(200)
ball.SetOutValue(5)
ball.Update()
for name, writer, target in (("ball.nii", vtkNIFTIImageWriter(), "volume-nii"),
                             ("ball.nii.gz", vtkNIFTIImageWriter(), "volume-nii-gz"),
                             ("ball.mha", vtkMetaImageWriter(), "volume-mha"),
                             ("ball.vti", vtkXMLImageDataWriter(), "volume-vti")):
    writer.SetInputConnection(ball.GetOutputPort())
    through(writer, target, name)
raw = vtkXMLImageDataWriter()
raw.SetInputConnection(ball.GetOutputPort())
through(raw, "volume-vti", "appended-raw.vti", lambda w: (w.SetDataModeToAppended(), w.EncodeAppendedDataOff()))
for mode in ("ascii", "binary"):
    legacy = vtkStructuredPointsWriter()
    legacy.SetInputConnection(ball.GetOutputPort())
    through(legacy, "volume-vtk", mode + ".vtk",
            lambda w: w.SetFileTypeToASCII() if mode == "ascii" else w.SetFileTypeToBinary())
voxels = bytes(ball.GetOutput().GetPointData().GetScalars().GetValue(i) for i in range(120))
header = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 6 5 4\nspacings: 1 1 2\nencoding: {}\n\n"
put("volume-nrrd", "raw.nrrd", header.format("raw").encode() + voxels)
put("volume-nrrd", "gzip.nrrd", header.format("gzip").encode() + gzip.compress(voxels))
put("volume-nrrd", "ascii.nrrd", header.format("ascii") + " ".join(str(v) for v in voxels) + "\n")
slc = "11111\n6 5 4 8\n1.0 1.0 2.0\n1 6 0 {}\n2 1 X"
icon = bytes(6)
put("volume-slc", "raw.slc", slc.format(0).encode() + icon + voxels)
rle = b""
for z in range(4):
    plane = voxels[z * 30:(z + 1) * 30]
    runs = bytes([0x80 | 30]) + plane + bytes([0])
    rle += f"{len(runs)} X".encode() + runs
put("volume-slc", "rle.slc", slc.format(1).encode() + icon + rle)

# Meshes: a coarse sphere.
sphere = vtkSphereSource()
sphere.SetThetaResolution(6)
sphere.SetPhiResolution(5)
sphere.Update()
for name, writer, target, configure in (
        ("ascii.ply", vtkPLYWriter(), "mesh-ply", lambda w: w.SetFileTypeToASCII()),
        ("binary.ply", vtkPLYWriter(), "mesh-ply", lambda w: w.SetFileTypeToBinary()),
        ("sphere.obj", vtkOBJWriter(), "mesh-obj", None),
        ("ascii.stl", vtkSTLWriter(), "mesh-stl", lambda w: w.SetFileTypeToASCII()),
        ("binary.stl", vtkSTLWriter(), "mesh-stl", lambda w: w.SetFileTypeToBinary()),
        ("ascii.vtp", vtkXMLPolyDataWriter(), "mesh-vtp", lambda w: w.SetDataModeToAscii()),
        ("appended.vtp", vtkXMLPolyDataWriter(), "mesh-vtp", None)):
    writer.SetInputConnection(sphere.GetOutputPort())
    through(writer, target, name, configure)
put("mesh-obj", "texture.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 -1/1/1\nl 1 2\n")
# Issue 9's last reader findings: an ASCII STL whose UTF-8 name VTK takes for binary (PVG reads
# it as text), OBJ faces with and without normals whose indices differ (refused: VTK drops faces)
# and with and without texture coordinates (every face reads).
tri = (" facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
       "  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n"
       "   vertex 0 0 1\n  endloop\n endfacet\n")
put("mesh-stl", "ascii-utf8-name-vtk-takes-for-binary.stl",
    ("solid 頭蓋骨の表面モデル\n" + tri + "endsolid 頭蓋骨の表面モデル\n").encode("utf-8"))
tetra = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\nvn 0 0 1\nvn 0 1 0\nvn 1 0 0\nvn 1 1 1\n"
put("mesh-obj", "faces-with-and-without-normals.obj", tetra + "f 1//2 2//3 3//1\nf 1 2 4\nf 1 3 4\n")
put("mesh-obj", "faces-with-and-without-tcoords.obj", tetra + "f 1 2 3\nf 1/1 2/2 4/4\nf 1/3 3/2 4/1\n")
points = sphere.GetOutput().GetPoints()
off = f"OFF\n{points.GetNumberOfPoints()} 2 0\n"
off += "".join("{} {} {}\n".format(*points.GetPoint(i)) for i in range(points.GetNumberOfPoints()))
off += "3 0 1 2\n4 0 1 2 3\n"
put("mesh-off", "sphere.off", off)
