// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// pvg topology: Owada's contour topology enumerator in batch. A contour stack (JSON, or cut
// from a label volume) in; per interspace the candidate counts and the ranked topologies, a
// report, and the mesh of the chosen candidates out.
#include "pvgAtomicFile.h"
#include "pvgCommand.h"
#include "pvgCommandLine.h"
#include "pvgContourStack.h"
#include "pvgError.h"
#include "pvgINRReader.h"
#include "pvgLabelContours.h"
#include "pvgMeshIO.h"
#include "pvgOffscreenPicture.h"
#include "pvgPatientSpace.h"
#include "pvgStackMesher.h"
#include "pvgStackRanking.h"
#include "pvgStackSurface.h"
#include "pvgVolumeIO.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

namespace
{
// Defaults and format lists come from the enumerator's options and Core: written once, there.
const std::string Usage = std::string() +
  "usage: pvg topology CONTOURS.json [--singularities N|auto|N,auto,...] [--count] [--top K]\n"
  "                    [--rank evidence|dissertation] [--candidate K] [--choose I,...]\n"
  "                    [--mesh OUT.vtp] [--smoothing loop|interpolating|none] [--subdivisions N]\n"
  "                    [--report REPORT.json] [--max-candidates N] [--png OUT.png]\n"
  "       pvg topology --from-labels MASK (--slices 10,18,26 | --every N | --every-mm MM)\n"
  "                    [--label L] [--contours-out STACK.json] [--space lps|ras|data]\n"
  "                    [options as above]\n\n"
  "Lists every way the contours of neighbouring slices can connect (Owada's topology\n"
  "enumerator: E0, E1_SI and E1_PC on the slices' contour trees), ranks them by the evidence\n"
  "in the contours (--rank) per interspace and over the whole stack, and meshes the chosen\n"
  "candidate into a closed surface, checked for self-intersection.\n\n"
  "  --singularities   singular points per interspace: one value for all, or a comma list;\n"
  "                    auto (default): the smallest number for which a candidate exists\n"
  "  --count           print the candidate counts only (never refused)\n"
  "  --top K           candidates listed per interspace (default " +
  pvg::cli::DefaultText(pvg::EnumerationOptions{}.TopK) +
  ")\n"
  "  --rank MODE       evidence (default): overlap of consecutive contours, cap costs growing "
  "with\n"
  "                    the contour's area and the spacing, fewest components of the whole object,\n"
  "                    then the dissertation's criteria; dissertation: fewest singular points, "
  "then\n"
  "                    the smallest sum of distances\n"
  "  --candidate K     the stack-wide candidate meshed (default 0, the best)\n"
  "  --choose I,...    instead: the rank meshed in each interspace (one value: all)\n"
  "  --mesh FILE       the surface (" +
  pvg::MeshExtensionList() +
  ")\n"
  "  --smoothing MODE  loop (default): Loop subdivision; interpolating: keeps the traced contours\n"
  "                    on the surface; none: the initial mesh\n"
  "  --subdivisions N  smoothing levels (default 2, at most 6)\n"
  "  --report FILE     JSON: per interspace the contour counts, singular points, candidates and\n"
  "                    the top K with their operators, correspondence and objective\n"
  "  --max-candidates N  refuse interspaces with more candidates (default " +
  pvg::cli::DefaultText(pvg::EnumerationOptions{}.MaximumCandidates) +
  ")\n"
  "  --png FILE        a picture of the mesh with the traced contours (needs a display: xvfb-run)\n"
  "  --from-labels F   cut the stack from a label volume (.nii.gz, .nrrd, .mha, .vti, .inr, "
  ".inr.gz)\n"
  "  --slices LIST     z indices to cut; --every N: every Nth slice; --every-mm MM: every MM\n"
  "  --label L         the label to outline (default: every non-zero voxel)\n"
  "  --contours-out F  write the cut stack as contour stack JSON\n"
  "  --space SPACE     the frame of --mesh from labels: lps (default: MASK's patient frame, as\n"
  "                    3D Slicer reads meshes), ras, or data (origin + index x spacing); a\n"
  "                    contour stack JSON's mesh stays in the stack's own units\n\n"
  "Bad input (a contour crossing itself or another, fewer than 3 points, two slices at one\n"
  "height, too many candidates) exits 2 with one line naming the slice and contour.\n";

std::vector<std::string> SplitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    items.push_back(item);
  }
  return items;
}

int ParseCount(const std::string& text, const std::string& option)
{
  try
  {
    std::size_t used = 0;
    const int value = std::stoi(text, &used);
    if (used == text.size() && value >= 0)
    {
      return value;
    }
  }
  catch (const std::exception&)
  {
  }
  throw pvg::InputError("option --" + option + " needs non-negative integers, not '" + text + "'");
}

void WritePicture(const std::string& path, vtkPolyData* mesh, const pvg::ContourStack& stack)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SplittingOff();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.93, 0.72, 0.58);
  actor->GetProperty()->SetOpacity(0.85);
  actor->GetProperty()->SetSpecular(0.2);
  vtkNew<vtkPolyData> contours;
  pvg::ContourStackToPolyData(stack, contours);
  vtkNew<vtkPolyDataMapper> contourMapper;
  contourMapper->SetInputData(contours);
  contourMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> contourActor;
  contourActor->SetMapper(contourMapper);
  contourActor->GetProperty()->SetColor(0.75, 0.1, 0.1);
  contourActor->GetProperty()->SetLineWidth(2.0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  renderer->AddActor(contourActor);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Elevation(-60.0);
  renderer->GetActiveCamera()->Azimuth(25.0);
  renderer->GetActiveCamera()->OrthogonalizeViewUp();
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Zoom(1.3);
  pvg::cli::WritePicture(renderer, 640, 480, path);
}

std::string Describe(const pvg::ContourStack& stack, std::size_t i,
                     const pvg::InterspaceCandidates& r)
{
  std::ostringstream line;
  line << "interspace " << i << " (z " << stack.Slices[i].Z << " to " << stack.Slices[i + 1].Z
       << "): " << r.LowerContours << " and " << r.UpperContours << " contours, "
       << r.SingularPoints << " singular points, "
       << (r.Saturated ? std::string("more than 2^64") : std::to_string(r.Count)) << " candidates";
  return line.str();
}

int Topology(const pvg::cli::Arguments& args)
{
  const pvg::cli::ParsedArguments parsed(args,
                                         { "singularities", "top", "choose", "mesh", "smoothing",
                                           "subdivisions", "report", "max-candidates", "png",
                                           "from-labels", "slices", "every", "every-mm", "label",
                                           "contours-out", "space", "rank", "candidate" },
                                         { "count" });
  const bool fromLabels = parsed.Has("from-labels");
  parsed.ExpectPositionals(fromLabels ? 0 : 1, fromLabels ? 0 : 1,
                           fromLabels ? "no CONTOURS.json with --from-labels"
                                      : "CONTOURS.json (see 'pvg topology --help')");
  // Outputs checked before any work: kinds, folders, and never an input (issue 9).
  parsed.CheckOutputs({ { "mesh", pvg::cli::OutputKind::Mesh },
                        { "report", pvg::cli::OutputKind::Json },
                        { "png", pvg::cli::OutputKind::Png },
                        { "contours-out", pvg::cli::OutputKind::Json } });
  const bool countOnly = parsed.Has("count");
  const int top =
    parsed.Value("top") ? ParseCount(*parsed.Value("top"), "top") : pvg::EnumerationOptions{}.TopK;
  if (top < 1)
  {
    throw pvg::InputError("option --top needs a positive integer");
  }
  double maximum = pvg::EnumerationOptions{}.MaximumCandidates;
  if (parsed.Value("max-candidates"))
  {
    maximum = parsed.Number("max-candidates").value();
    if (!(maximum > 0.0))
    {
      throw pvg::InputError("option --max-candidates needs a positive number");
    }
  }
  std::vector<int> singular, choose;
  if (const auto value = parsed.Value("singularities"))
  {
    for (const std::string& item : SplitList(*value))
    {
      singular.push_back(item == "auto" ? -1 : ParseCount(item, "singularities"));
    }
  }
  if (const auto value = parsed.Value("choose"))
  {
    for (const std::string& item : SplitList(*value))
    {
      choose.push_back(ParseCount(item, "choose"));
    }
  }
  pvg::StackSmoothing smoothing = pvg::StackSmoothing::Loop;
  if (const auto value = parsed.Value("smoothing"))
  {
    if (*value == "loop")
      smoothing = pvg::StackSmoothing::Loop;
    else if (*value == "interpolating")
      smoothing = pvg::StackSmoothing::Interpolating;
    else if (*value == "none")
      smoothing = pvg::StackSmoothing::None;
    else
      throw pvg::InputError("option --smoothing takes loop, interpolating or none, not '" + *value +
                            "'");
  }
  const int subdivisions =
    parsed.Value("subdivisions") ? ParseCount(*parsed.Value("subdivisions"), "subdivisions") : 2;
  pvg::CheckSubdivisions(subdivisions, 0.0); // the level limit, before any work
  const pvg::TopologyRanking ranking = parsed.Value("rank")
    ? pvg::ParseTopologyRanking(*parsed.Value("rank"))
    : pvg::TopologyRanking::Evidence;
  const int candidate =
    parsed.Value("candidate") ? ParseCount(*parsed.Value("candidate"), "candidate") : 0;
  const auto meshPath = parsed.Value("mesh");
  const auto reportPath = parsed.Value("report");
  const auto pngPath = parsed.Value("png");
  if (pngPath)
  {
    pvg::cli::RequireDisplay(); // before the work, not after it
  }
  if (meshPath && !pvg::IsMeshPath(*meshPath))
  {
    throw pvg::InputError(*meshPath + ": not a mesh format PVG writes (" +
                          pvg::MeshExtensionList() + ")");
  }
  const pvg::MeshSpace space = parsed.Value("space")
    ? pvg::ParseMeshSpace(*parsed.Value("space"))
    : (fromLabels ? pvg::DefaultMeshSpace : pvg::MeshSpace::Data);
  if (space != pvg::MeshSpace::Data && !fromLabels)
  {
    throw pvg::InputError("--space " + *parsed.Value("space") +
                          " needs --from-labels: a contour stack has no patient frame");
  }
  vtkSmartPointer<vtkImageData> labelVolume; // the patient frame of a mesh from labels

  // The stack.
  pvg::ContourStack stack;
  std::string source;
  if (fromLabels)
  {
    source = *parsed.Value("from-labels");
    vtkSmartPointer<vtkImageData> labels =
      pvg::IsINRPath(source) ? pvg::ReadINRImage(source) : pvg::ReadVolume(source);
    labelVolume = labels;
    pvg::LabelContourOptions options;
    if (parsed.Value("label"))
    {
      options.Label = ParseCount(*parsed.Value("label"), "label");
    }
    std::vector<int> slices;
    if (const auto list = parsed.Value("slices"))
    {
      for (const std::string& item : SplitList(*list))
      {
        slices.push_back(ParseCount(item, "slices"));
      }
    }
    else if (parsed.Value("every"))
    {
      slices = pvg::EveryNthSlice(labels, std::max(1, ParseCount(*parsed.Value("every"), "every")),
                                  options.Label);
    }
    else if (parsed.Value("every-mm"))
    {
      const double mm = parsed.Number("every-mm").value();
      if (!(mm > 0.0))
      {
        throw pvg::InputError("option --every-mm needs a positive number");
      }
      slices = pvg::EveryNthSlice(
        labels, std::max(1, int(std::lround(mm / labels->GetSpacing()[2]))), options.Label);
    }
    else
    {
      throw pvg::InputError("--from-labels needs --slices LIST, --every N or --every-mm MM");
    }
    try
    {
      stack = pvg::ContoursFromLabels(labels, slices, options);
    }
    catch (const pvg::InputError& e)
    {
      throw pvg::InputError(source + ": " + e.what());
    }
    if (const auto out = parsed.Value("contours-out"))
    {
      pvg::WriteContourStackFile(*out, stack);
    }
  }
  else
  {
    source = parsed.Positionals()[0];
    stack = pvg::ReadContourStackFile(source);
  }
  if (stack.Slices.size() < 2 && !countOnly && (meshPath || pngPath))
  {
    throw pvg::InputError(source + ": a mesh needs at least 2 slices");
  }

  pvg::StackRankingOptions options;
  options.Ranking = ranking;
  options.StackTopK = top;
  options.Topology.Enumeration.CountOnly = countOnly;
  options.Topology.Enumeration.MaximumCandidates = maximum;
  int most = top - 1;
  for (int c : choose)
  {
    most = std::max(most, c);
  }
  options.Topology.Enumeration.TopK = most + 1;
  options.StackTopK = std::max(top, candidate + 1);
  const std::size_t interspaces = stack.Slices.empty() ? 0 : stack.Slices.size() - 1;
  if (singular.size() > 1 && singular.size() != interspaces)
  {
    throw pvg::InputError("--singularities lists " + std::to_string(singular.size()) +
                          " values for " + std::to_string(interspaces) + " interspaces");
  }
  if (choose.size() > 1 && choose.size() != interspaces)
  {
    throw pvg::InputError("--choose lists " + std::to_string(choose.size()) + " values for " +
                          std::to_string(interspaces) + " interspaces");
  }
  for (std::size_t i = 0; i < interspaces; ++i)
  {
    options.Topology.SingularPoints.push_back(singular.empty()         ? -1
                                                : singular.size() == 1 ? singular[0]
                                                                       : singular[i]);
  }
  pvg::StackTopology topology;
  try
  {
    topology = pvg::RankStack(stack, options);
  }
  catch (const pvg::InputError& e)
  {
    throw pvg::InputError(source + ": " + e.what());
  }
  const std::vector<pvg::InterspaceCandidates>& results = topology.Interspaces;
  // The ranks meshed: the stack candidate's, or the explicit --choose.
  std::vector<int> chosenRanks;
  if (!countOnly)
  {
    if (candidate >= int(topology.Candidates.size()))
    {
      throw pvg::InputError(source + ": " + std::to_string(topology.Candidates.size()) +
                            " stack candidates are listed; there is no candidate " +
                            std::to_string(candidate));
    }
    chosenRanks = topology.Candidates.empty() ? std::vector<int>(interspaces, 0)
                                              : topology.Candidates[std::size_t(candidate)].Ranks;
    for (std::size_t i = 0; i < interspaces && !choose.empty(); ++i)
    {
      chosenRanks[i] = choose.size() == 1 ? choose[0] : choose[i];
    }
  }

  // Listing: the counts, and with them the best (or chosen) candidates.
  for (std::size_t i = 0; i < results.size(); ++i)
  {
    std::cout << Describe(stack, i, results[i]) << "\n";
    if (!countOnly && !results[i].Top.empty())
    {
      const std::size_t shown = std::min<std::size_t>(results[i].Top.size(), std::size_t(top));
      for (std::size_t k = 0; k < shown; ++k)
      {
        const auto& c = results[i].Top[k];
        std::cout << "  " << (int(k) == chosenRanks[i] ? "*" : " ") << k << "  ";
        if (topology.Ranking == pvg::TopologyRanking::Evidence)
        {
          std::cout << "cost " << c.Cost << "  ";
        }
        std::cout << c.SingularPoints << " sp  objective " << c.Objective << "  "
                  << pvg::DescribeOperators(c) << "  [" << pvg::DescribeCorrespondence(c) << "]\n";
      }
    }
  }
  if (countOnly)
  {
    if (reportPath)
    {
      pvg::WriteTextFile(*reportPath,
                         pvg::StackTopologyReportJSON(stack, topology, {}, std::size_t(top)));
    }
    return pvg::cli::ExitSuccess;
  }
  std::cout << "stack candidates (" << pvg::TopologyRankingName(topology.Ranking) << " ranking):\n";
  for (std::size_t k = 0; k < topology.Candidates.size() && k < std::size_t(top); ++k)
  {
    const pvg::StackCandidate& c = topology.Candidates[k];
    std::cout << "  " << (int(k) == candidate && choose.empty() ? "*" : " ") << k << "  "
              << c.Components << " component(s), cost " << c.Cost << ", " << c.SingularPoints
              << " singular points, objective " << c.Objective << "  [";
    for (std::size_t i = 0; i < c.Ranks.size(); ++i)
    {
      std::cout << (i ? "," : "") << c.Ranks[i];
    }
    std::cout << "]\n";
  }
  std::vector<pvg::TopologyCandidate> chosen;
  try
  {
    chosen = pvg::ChosenCandidates(topology, chosenRanks);
  }
  catch (const pvg::InputError& e)
  {
    throw pvg::InputError(source + ": " + e.what());
  }
  if (meshPath || pngPath || reportPath)
  {
    nlohmann::json report = nlohmann::json::parse(
      pvg::StackTopologyReportJSON(stack, topology, chosenRanks, std::size_t(top)));
    report["chosen_candidate"] =
      choose.empty() ? nlohmann::json(candidate) : nlohmann::json(nullptr);
    report["components"] = pvg::CountStackComponents(stack, chosen);
    if (meshPath || pngPath)
    {
      pvg::StackMeshResult result = pvg::BuildStackMesh(stack, chosen, smoothing, subdivisions);
      report["mesh"] = nlohmann::json::parse(pvg::StackMeshReport(result));
      if (meshPath)
      {
        pvg::WriteMesh(*meshPath,
                       labelVolume
                         ? pvg::MeshToSpace(result.Smoothed, labelVolume, space).GetPointer()
                         : result.Smoothed.GetPointer());
      }
      if (pngPath)
      {
        WritePicture(*pngPath, result.Smoothed, stack);
      }
      std::cout << "mesh: " << result.Smoothed->GetNumberOfPolys() << " triangles, "
                << result.Check.Components << " component(s), Euler characteristic "
                << result.Check.EulerCharacteristic << " (expected " << result.ExpectedEuler
                << "), " << (result.SelfIntersecting ? "self-intersecting" : "no self-intersection")
                << "\n";
    }
    if (reportPath)
    {
      pvg::WriteTextFile(*reportPath, report.dump(2) + "\n");
    }
  }
  return pvg::cli::ExitSuccess;
}

const pvg::cli::Registration TopologyRegistration(
  { "topology", "enumerate, rank and mesh the topologies connecting traced contours", Usage,
    Topology });
}
