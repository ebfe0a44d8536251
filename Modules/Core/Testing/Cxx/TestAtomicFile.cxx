// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Files are written to a temporary name and renamed: a failure leaves the old file intact.
#include "pvgAtomicFile.h"
#include "pvgError.h"

#include "pvgCoreTestSupport.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

using pvg::testing::TestFolder;

TEST(AtomicFile, WritesAndReplaces)
{
  const fs::path folder = TestFolder("AtomicFileWrites");
  const std::string path = (folder / "out.json").string();
  pvg::WriteTextFile(path, "first");
  EXPECT_EQ(pvg::ReadTextFile(path), "first");
  pvg::WriteTextFile(path, "second");
  EXPECT_EQ(pvg::ReadTextFile(path), "second");
  // Nothing but the destination is left in the folder.
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
}

TEST(AtomicFile, UncommittedWriteLeavesDestinationAlone)
{
  const fs::path folder = TestFolder("AtomicFileAbort");
  const std::string path = (folder / "mask.nii.gz").string();
  pvg::WriteTextFile(path, "precious");
  {
    pvg::AtomicFile file(path);
    EXPECT_NE(file.TemporaryPath(), path);
    EXPECT_EQ(fs::path(file.TemporaryPath()).parent_path(), folder);
    EXPECT_NE(file.TemporaryPath().find(".nii.gz"), std::string::npos)
      << "writers choose formats by extension, so the temporary keeps it";
    std::ofstream(file.TemporaryPath()) << "half";
    // No Commit(): as if the writer threw.
  }
  EXPECT_EQ(pvg::ReadTextFile(path), "precious");
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);
}

TEST(AtomicFile, ErrorsNameTheFile)
{
  try
  {
    pvg::WriteTextFile("/nonexistent-folder-pvg/x.json", "x");
    FAIL() << "expected an error";
  }
  catch (const pvg::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder-pvg/x.json"), std::string::npos);
  }
  EXPECT_THROW(pvg::ReadTextFile("/nonexistent-folder-pvg/x.json"), pvg::InputError);
  EXPECT_THROW(pvg::ReadTextFile("/"), pvg::InputError);
  pvg::AtomicFile file((TestFolder("AtomicFileEmpty") / "empty.txt").string());
  EXPECT_THROW(file.Commit(), pvg::Error) << "nothing was written";
}

TEST(Error, OneLine)
{
  EXPECT_EQ(pvg::OneLine("a\nb\r\nc\n"), "a; b; c");
  EXPECT_EQ(pvg::OneLine("plain"), "plain");
}
