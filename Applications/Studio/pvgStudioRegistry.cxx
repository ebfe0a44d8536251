// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgStudioRegistry.h"

#include <algorithm>

namespace pvg
{
namespace
{
std::vector<StudioWorkflowInfo>& Registry()
{
  static std::vector<StudioWorkflowInfo> registry; // built during static initialisation
  return registry;
}
}

StudioWorkflowRegistration::StudioWorkflowRegistration(StudioWorkflowInfo info)
{
  std::vector<StudioWorkflowInfo>& registry = Registry();
  registry.push_back(std::move(info));
  std::stable_sort(registry.begin(), registry.end(),
                   [](const StudioWorkflowInfo& a, const StudioWorkflowInfo& b) {
                     return a.Order != b.Order ? a.Order < b.Order : a.Id < b.Id;
                   });
}

const std::vector<StudioWorkflowInfo>& StudioWorkflows()
{
  return Registry();
}

const StudioWorkflowInfo* FindStudioWorkflow(const QString& id)
{
  for (const StudioWorkflowInfo& info : Registry())
  {
    if (info.Id == id)
    {
      return &info;
    }
  }
  return nullptr;
}

QString StudioWorkflowIds()
{
  QStringList ids;
  for (const StudioWorkflowInfo& info : Registry())
  {
    ids << info.Id;
  }
  if (ids.size() < 2)
  {
    return ids.join(QString());
  }
  const QString last = ids.takeLast();
  return ids.join(QStringLiteral(", ")) + QStringLiteral(" or ") + last;
}
}
