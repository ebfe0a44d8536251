// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Outputs all or nothing (issue 9): a transaction commits every staged file or none, a full
// disk is an error for every writer (not a truncated file committed with success), signals
// remove temporaries, and the temporaries of a dead process go on the next write there.
#include "pvgAtomicFile.h"
#include "pvgError.h"
#include "pvgMeshIO.h"
#include "pvgVolumeIO.h"

#include "pvgCoreTestSupport.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
using pvg::testing::TestFolder;

std::string Content(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::size_t FileCount(const fs::path& folder)
{
  return static_cast<std::size_t>(
    std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}

// The id of a process that has ended (a child reaped at once).
pid_t DeadPid()
{
  const pid_t child = ::fork();
  if (child == 0)
  {
    ::_exit(0);
  }
  ::waitpid(child, nullptr, 0);
  return child;
}
}

TEST(OutputTransaction, CommitsAllOrNothing)
{
  const fs::path folder = TestFolder("OutputTransactionAll");
  const fs::path a = folder / "a.json", b = folder / "b.json";
  pvg::WriteTextFile(a.string(), "old a");
  {
    pvg::OutputTransaction outputs;
    pvg::WriteTextFile(a.string(), "new a");
    pvg::WriteTextFile(b.string(), "new b");
    EXPECT_EQ(Content(a), "old a") << "staged, not yet committed";
    EXPECT_FALSE(fs::exists(b));
    // No Commit(): the command failed later.
  }
  EXPECT_EQ(Content(a), "old a");
  EXPECT_FALSE(fs::exists(b));
  EXPECT_EQ(FileCount(folder), 1u) << "no temporary left";
  {
    pvg::OutputTransaction outputs;
    pvg::WriteTextFile(a.string(), "new a");
    pvg::WriteTextFile(b.string(), "new b");
    EXPECT_EQ(outputs.Staged().size(), 2u);
    outputs.Commit();
  }
  EXPECT_EQ(Content(a), "new a");
  EXPECT_EQ(Content(b), "new b");
  EXPECT_EQ(FileCount(folder), 2u);
}

TEST(OutputTransaction, AFailedRenamePutsEveryFileBack)
{
  const fs::path folder = TestFolder("OutputTransactionRollback");
  const fs::path a = folder / "a.json", blocked = folder / "blocked.json";
  pvg::WriteTextFile(a.string(), "old a");
  {
    pvg::OutputTransaction outputs;
    pvg::WriteTextFile(a.string(), "new a");
    pvg::WriteTextFile(blocked.string(), "new");
    // Between staging and committing, the second destination becomes a non-empty folder:
    // its rename fails after the first one succeeded.
    fs::create_directories(blocked / "inside");
    EXPECT_THROW(outputs.Commit(), pvg::Error);
  }
  EXPECT_EQ(Content(a), "old a") << "the first file was restored";
  EXPECT_TRUE(fs::is_directory(blocked));
  EXPECT_EQ(FileCount(folder), 2u) << "no temporary or backup left";
}

TEST(OutputTransaction, StaleTemporariesOfDeadProcessesAreRemoved)
{
  const fs::path folder = TestFolder("OutputTransactionStale");
  const std::string dead = std::to_string(DeadPid());
  const fs::path stale = folder / (".mask.pvg-tmp-" + dead + "-3.nii.gz");
  const fs::path mine = folder / (".mask.pvg-tmp-" + std::to_string(::getpid()) + "-99.nii.gz");
  const fs::path backup = folder / (".report.json.pvg-bak-" + dead + "-4");
  const fs::path unrelated = folder / ".hidden-notes.txt";
  for (const auto& p : { stale, mine, backup, unrelated })
  {
    std::ofstream(p) << "x";
  }
  EXPECT_EQ(pvg::RemoveStaleTemporaries(folder.string()), 2);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(mine)) << "a live process's temporary stays";
  EXPECT_TRUE(fs::exists(folder / "report.json")) << "a backup whose file is gone is restored";
  EXPECT_TRUE(fs::exists(unrelated));
}

TEST(OutputTransaction, SameFileByDeviceAndInode)
{
  const fs::path folder = TestFolder("OutputTransactionSame");
  const fs::path a = folder / "a.json";
  std::ofstream(a) << "x";
  fs::create_hard_link(a, folder / "link.json");
  EXPECT_TRUE(pvg::SameFile(a.string(), (folder / "link.json").string()));
  EXPECT_TRUE(pvg::SameFile(a.string(), (folder / "." / "a.json").string()));
  EXPECT_FALSE(pvg::SameFile(a.string(), (folder / "missing.json").string()));
}

namespace
{
// Run in a death-test child: a temporary half written, then SIGTERM.
void WriteHalfAndDie(const fs::path& folder)
{
  pvg::AtomicFile file((folder / "big.nii").string());
  std::ofstream(file.TemporaryPath()) << "half written";
  std::raise(SIGTERM);
}

// Run in a death-test child: every writer under a 64 kB file-size limit; exits 0 when each
// one failed and nothing, not even a temporary, is left in the folder.
void WriteEverythingOnAFullDisk(const fs::path& folder)
{
  std::signal(SIGXFSZ, SIG_IGN);
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(64, 64, 64);
  volume->AllocateScalars(VTK_FLOAT, 1);
  auto* v = static_cast<float*>(volume->GetScalarPointer());
  std::mt19937 random(5);
  std::uniform_real_distribution<float> uniform(0.0f, 1000.0f);
  for (vtkIdType i = 0; i < volume->GetNumberOfPoints(); ++i)
  {
    v[i] = uniform(random); // noise: compressed, it still needs far more than the limit
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(300);
  sphere->SetPhiResolution(300);
  sphere->Update();
  struct rlimit limit;
  limit.rlim_cur = limit.rlim_max = 64 * 1024;
  ::setrlimit(RLIMIT_FSIZE, &limit);
  int failures = 0;
  for (const char* name : { "v.nii", "v.nii.gz", "v.nrrd", "v.mha", "v.vti", "v.vtk" })
  {
    try
    {
      pvg::WriteVolume((folder / name).string(), volume);
      std::fprintf(stderr, "%s committed\n", name);
    }
    catch (const pvg::Error&)
    {
      ++failures;
    }
  }
  for (const char* name : { "m.vtp", "m.ply", "m.obj", "m.stl", "m.off" })
  {
    try
    {
      pvg::WriteMesh((folder / name).string(), sphere->GetOutput());
      std::fprintf(stderr, "%s committed\n", name);
    }
    catch (const pvg::Error&)
    {
      ++failures;
    }
  }
  try
  {
    pvg::WriteTextFile((folder / "t.json").string(), std::string(100000, ' '));
    std::fprintf(stderr, "t.json committed\n");
  }
  catch (const pvg::Error&)
  {
    ++failures;
  }
  std::exit(failures == 12 && FileCount(folder) == 0 ? 0 : 1);
}
}

TEST(OutputTransactionDeathTest, SigtermRemovesTemporaries)
{
  const fs::path folder = TestFolder("OutputTransactionSignal");
  EXPECT_EXIT(WriteHalfAndDie(folder), ::testing::KilledBySignal(SIGTERM), "");
  EXPECT_EQ(FileCount(folder), 0u) << "the temporary was removed by the handler";
}

TEST(OutputTransactionDeathTest, FullDiskIsAnErrorForEveryWriter)
{
  // A file-size limit with SIGXFSZ ignored behaves as a full disk: writes fail with EFBIG.
  // ITK's NIfTI and VTK's XML, PLY and OBJ writers used to commit a truncated file.
  const fs::path folder = TestFolder("OutputTransactionFull");
  EXPECT_EXIT(WriteEverythingOnAFullDisk(folder), ::testing::ExitedWithCode(0), "");
  EXPECT_EQ(FileCount(folder), 0u) << "nothing committed, no temporary left";
}

TEST(OutputTransaction, DicomSeriesIsStagedWhole)
{
  // A DICOM series is a folder of slices: inside a transaction it must appear only when the
  // command commits, and a command that fails must leave no series and no temporary folder
  // (it used to be renamed into place at once, whatever became of the command).
  const fs::path folder = TestFolder("OutputTransactionDicom");
  vtkNew<vtkImageData> image;
  image->SetDimensions(6, 5, 3);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* voxels = static_cast<short*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    voxels[i] = static_cast<short>(i % 97);
  }
  const fs::path series = folder / "series";
  {
    pvg::OutputTransaction outputs;
    pvg::WriteDicomSeries(series.string(), image);
    EXPECT_FALSE(fs::exists(series)) << "staged, not yet committed";
    EXPECT_EQ(FileCount(folder), 1u) << "one temporary folder";
  }
  EXPECT_EQ(FileCount(folder), 0u) << "an uncommitted series leaves nothing";
  {
    pvg::OutputTransaction outputs;
    pvg::WriteDicomSeries(series.string(), image);
    outputs.Commit();
  }
  ASSERT_TRUE(fs::is_directory(series));
  EXPECT_EQ(FileCount(series), 3u) << "one file per slice";
  EXPECT_EQ(FileCount(folder), 1u) << "no temporary left";
  EXPECT_EQ(pvg::ReadVolume(series.string())->GetNumberOfPoints(), 90);
}

TEST(OutputTransaction, StaleSeriesFolderOfADeadProcessIsRemoved)
{
  const fs::path folder = TestFolder("OutputTransactionDicomStale");
  const fs::path stale = folder / (".series.pvg-tmp-" + std::to_string(DeadPid()) + "-0");
  fs::create_directory(stale);
  std::ofstream(stale / "IM0001.dcm") << "x";
  EXPECT_EQ(pvg::RemoveStaleTemporaries(folder.string()), 1);
  EXPECT_FALSE(fs::exists(stale));
}
