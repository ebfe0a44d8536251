// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for one of PVG's JSON formats, chosen at compile time (PVG_FUZZ_FORMAT):
// any input must parse or raise pvg::Error; anything else (another exception, a crash, a
// sanitizer report, a runaway) is a finding. Built by Testing/Fuzz/CMakeLists.txt.
#include "pvgError.h"
#include "pvgJsonFormats.h"

#if PVG_FUZZ_FORMAT == 3
#include "pvgContourStack.h"
#elif PVG_FUZZ_FORMAT == 4
#include "pvgSketchScript.h"
#elif PVG_FUZZ_FORMAT == 5
#include "pvgTransferFunctionPresetFile.h"
#elif PVG_FUZZ_FORMAT == 6
#include "pvgKnifeScript.h"
#elif PVG_FUZZ_FORMAT == 7
#include "pvgIllustrationModel.h"
#endif

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  try
  {
#if PVG_FUZZ_FORMAT == 1
    pvg::FormatStroke(pvg::ParseStroke(text, "fuzz"));
#elif PVG_FUZZ_FORMAT == 2
    pvg::FormatCamera(pvg::ParseCamera(text, "fuzz"));
#elif PVG_FUZZ_FORMAT == 3
    pvg::ParseContourStack(text, "fuzz");
#elif PVG_FUZZ_FORMAT == 4
    pvg::ParseSketchScript(text, "fuzz");
#elif PVG_FUZZ_FORMAT == 5
    pvg::ParsePresets(text, "fuzz");
#elif PVG_FUZZ_FORMAT == 6
    pvg::FormatKnifeScript(pvg::ParseKnifeScript(text, "fuzz"));
#elif PVG_FUZZ_FORMAT == 7
    // Files resolve against Data/Illustration, so the seeds (its models) open their meshes and
    // images and mutations reach the validation behind the JSON (regions, textures, nesting).
    pvg::ParseIllustrationModel(text, "fuzz", PVG_FUZZ_MODEL_DIR);
#endif
  }
  catch (const pvg::Error&)
  {
  }
  return 0;
}
