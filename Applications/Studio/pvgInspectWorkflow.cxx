// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Inspect: look at the data with the studio's trackball camera. No panel, no style of its own,
// no options: the smallest registered workflow (see pvgStudioRegistry.h).
#include "pvgStudioRegistry.h"

namespace pvg
{
namespace
{
class InspectWorkflow : public StudioWorkflow
{
};

const StudioWorkflowRegistration Registration({
  QStringLiteral("inspect"),
  QStringLiteral("Inspect"),
  QStringLiteral("turn, zoom and pan the data with the trackball camera"),
  0, // first in the menu: the mode the studio starts in
  StudioStartData::DefaultHead,
  false, // volumes open in the catcher
  true,  // meshes open here
  {},
  {},
  []() { return std::make_unique<InspectWorkflow>(); },
});
}
}
