// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgCoreTestSupport.h
 * @brief Small helpers the Core tests share: scratch folders and checks of one-line errors.
 */
#ifndef pvgCoreTestSupport_h
#define pvgCoreTestSupport_h

#include "pvgError.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace pvg
{
namespace testing
{
/// An empty folder for one test, under $PVG_TEST_TMP (set by CTest) or the system's temp folder.
inline std::filesystem::path TestFolder(const std::string& name)
{
  const char* tmp = std::getenv("PVG_TEST_TMP");
  const std::filesystem::path folder =
    std::filesystem::path(tmp ? tmp : std::filesystem::temp_directory_path().string()) / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

/// The message of the pvg::InputError that `action` throws; a failure if it throws none or
/// another kind.
template<typename Action>
std::string InputErrorOf(Action&& action, const std::string& what)
{
  try
  {
    action();
  }
  catch (const pvg::InputError& e)
  {
    return e.what();
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << what << ": not an InputError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << what << " did not fail";
  return "";
}

/// A message is one line that starts with the file's path and says what is wrong.
inline void ExpectOneLineNaming(const std::string& message, const std::string& path)
{
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind(path, 0), 0u) << "message should start with the path: " << message;
  EXPECT_GT(message.size(), path.size() + 4) << "and say what is wrong: " << message;
}
}
}

#endif
