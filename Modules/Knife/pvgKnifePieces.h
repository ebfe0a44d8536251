// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgKnifePieces.h
 * @brief A knife session's kept or discarded pieces as one vtkPolyData, for the filter's output
 * ports and for `pvg knife`'s files and picture.
 */
#ifndef pvgKnifePieces_h
#define pvgKnifePieces_h

#include "PVGKnifeModule.h"
#include "pvgKnifeSession.h"

class vtkPolyData;

namespace pvg
{
namespace arrays
{
/// Textured caps (pvgKnifeCapTexture.h): point and cell scalars, unsigned char RGB.
constexpr const char* Colour = "Colour";
}

/**
 * The pieces whose Kept flag equals `kept`, appended into `output` (replaced) with the cell
 * arrays pvg::arrays::Cap (1 on a cap, 0 on the surface) and pvg::arrays::PieceId (the index of
 * the piece in `outcome.Pieces`); when the pieces' caps are textured (pvg::TextureKnifeCaps),
 * also the point and cell scalars pvg::arrays::Colour (unsigned char RGB).
 */
PVGKNIFE_EXPORT void KnifePiecesToPolyData(const KnifeOutcome& outcome, bool kept,
                                           vtkPolyData* output);
}

#endif
