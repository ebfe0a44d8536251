// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// GIMP patterns: the format on made-up bytes, and the installed patterns when present.
#include "pvgError.h"
#include "pvgGimpPattern.h"
#include "vtkPVGGimpPatternReader.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace
{
void Put(std::vector<unsigned char>& b, std::uint32_t v)
{
  for (int s = 24; s >= 0; s -= 8)
  {
    b.push_back(static_cast<unsigned char>(v >> s));
  }
}

std::vector<unsigned char> Pattern(std::uint32_t w, std::uint32_t h, std::uint32_t bytes,
                                   const std::string& name, std::uint32_t version = 1,
                                   const char* magic = "GPAT")
{
  std::vector<unsigned char> b;
  Put(b, static_cast<std::uint32_t>(24 + name.size() + 1));
  Put(b, version);
  Put(b, w);
  Put(b, h);
  Put(b, bytes);
  b.insert(b.end(), magic, magic + 4);
  b.insert(b.end(), name.begin(), name.end());
  b.push_back(0);
  for (std::uint32_t i = 0; i < w * h * bytes; ++i)
  {
    b.push_back(static_cast<unsigned char>(i * 7));
  }
  return b;
}

TEST(GimpPattern, ParsesHeaderNameAndPixels)
{
  const pvg::GimpPattern p = pvg::ParseGimpPattern(Pattern(3, 2, 3, "Tiny"), "tiny");
  EXPECT_EQ(p.Name, "Tiny");
  EXPECT_EQ(p.Width, 3);
  EXPECT_EQ(p.Height, 2);
  EXPECT_EQ(p.Bytes, 3);
  ASSERT_EQ(p.Pixels.size(), 18u);
  EXPECT_EQ(p.Pixels[5], 35);
}

TEST(GimpPattern, RefusesWhatIsNotAPattern)
{
  auto message = [](const std::vector<unsigned char>& bytes) {
    try
    {
      pvg::ParseGimpPattern(bytes, "x.pat");
    }
    catch (const pvg::InputError& e)
    {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(Pattern(3, 2, 3, "a", 1, "GIMP")).find("magic"), std::string::npos);
  EXPECT_NE(message(Pattern(3, 2, 3, "a", 2)).find("version"), std::string::npos);
  EXPECT_NE(message(Pattern(0, 2, 3, "a")).find("0x2"), std::string::npos);
  EXPECT_NE(message(Pattern(3, 2, 5, "a")).find("bytes per pixel"), std::string::npos);
  std::vector<unsigned char> cut = Pattern(3, 2, 3, "a");
  cut.resize(cut.size() - 1);
  EXPECT_NE(message(cut).find("truncated"), std::string::npos);
  EXPECT_NE(message({}).find("x.pat"), std::string::npos);
  EXPECT_THROW(pvg::ReadGimpPattern("/nonexistent/none.pat"), pvg::InputError);
}

TEST(GimpPattern, ReaderGivesVTKRowOrder)
{
  const std::string path = pvg::FindGimpPattern("Stone/granite1.pat");
  if (path.empty())
  {
    GTEST_SKIP() << "gimp-data's Stone/granite1.pat is not installed";
  }
  const pvg::GimpPattern p = pvg::ReadGimpPattern(path);
  vtkNew<vtkPVGGimpPatternReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], p.Width);
  EXPECT_EQ(dims[1], p.Height);
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  ASSERT_NE(pixels, nullptr);
  EXPECT_EQ(pixels->GetNumberOfComponents(), p.Bytes);
  // VTK's row 0 is the pattern's last row.
  EXPECT_EQ(pixels->GetValue(0),
            p.Pixels[static_cast<std::size_t>(p.Height - 1) * p.Width * p.Bytes]);
  EXPECT_STREQ(reader->GetErrorMessage(), "");

  vtkNew<vtkPVGGimpPatternReader> bad;
  bad->SetFileName("/nonexistent/none.pat");
  bad->Update();
  EXPECT_NE(std::string(bad->GetErrorMessage()).find("cannot open"), std::string::npos);
}
}
