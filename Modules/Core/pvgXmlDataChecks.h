// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file pvgXmlDataChecks.h
 * @brief Internal to PVG::Core: a check of a VTK XML file's binary data-array headers before
 *        VTK's XML readers trust them (not installed).
 *
 * A VTK XML data array in binary or appended form starts with a header of header_type words:
 * one byte count when uncompressed; when compressed, the block count n, the block size, the
 * last block's size and the n compressed block sizes. VTK's readers allocate from these words
 * before reading any data: a garbled block count of about 4e9 made vtkXMLPolyDataReader
 * allocate 16 GB and run for minutes (fuzz-mesh-vtp). This check decodes each header and
 * requires that it and the bytes it announces fit in the file, and that the uncompressed size
 * is at most deflate's largest ratio (1032:1) of the compressed one.
 */
#ifndef pvgXmlDataChecks_h
#define pvgXmlDataChecks_h

#include <string>

namespace pvg
{
namespace xmlio
{
/// Throws pvg::InputError naming the file and the array when a binary or appended data
/// array's header announces more than the file can hold. Files with ASCII arrays only pass.
void CheckDataArrayHeaders(const std::string& path);
}
}

#endif
