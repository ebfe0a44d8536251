// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgEvaluationViews.h
 * @brief The views the catcher is evaluated from: six anatomical and four oblique ones, and
 *        the overlap figures (Dice, precision, recall) of a result against its truth.
 *
 * An oblique view turns the camera of one anatomical view towards another by 30 or 60 degrees
 * (a rotation in the plane of the two viewing directions, about the focal point), so that no
 * principal axis of the head is aligned with the view. Shared by pvg-catcher-evaluation and the
 * tests, so the tests check a subset of what the evaluation's table reports.
 */
#ifndef pvgEvaluationViews_h
#define pvgEvaluationViews_h

#include "pvgCamera.h"

#include <string>
#include <vector>

class vtkImageData;

namespace pvg
{
namespace testing
{
struct EvaluationView
{
  std::string Name; ///< "left", ..., or "left>anterior 30"
  Camera View;
};

/// The camera of anatomical view `from` turned by `degrees` towards view `to` (which must not
/// be opposite to `from`), at a distance that shows the volume from either.
Camera ObliqueCamera(vtkImageData* volume, const std::string& from, const std::string& to,
                     double degrees, int width = 800, int height = 600);

/// The six anatomical views, then left>anterior 30, anterior>superior 60, right>posterior 30
/// and posterior>inferior 60.
std::vector<EvaluationView> EvaluationViews(vtkImageData* volume, int width = 800,
                                            int height = 600);

struct Overlap
{
  double Dice = 0.0;
  double Precision = 0.0; ///< caught and true / caught (1 when nothing is caught)
  double Recall = 0.0;    ///< caught and true / true
};

/// The overlap of the non-zero voxels of `result` with those of `truth` (all 0 when `result`
/// has no scalars, as an empty result does).
Overlap CompareMasks(vtkImageData* result, vtkImageData* truth);
}
}

#endif
