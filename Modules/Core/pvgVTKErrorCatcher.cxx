// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pvgVTKErrorCatcher.h"

#include "pvgError.h"

#include <vtkObject.h>
#include <vtkObjectFactory.h>
#include <vtkXMLReader.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>

#include <fcntl.h>
#include <unistd.h>

namespace pvg
{
vtkStandardNewMacro(ErrorCollector);

void ErrorCollector::Execute(vtkObject*, unsigned long event, void* callData)
{
  if (event == vtkCommand::WarningEvent)
  {
    // Warnings are absorbed, but some readers warn where they fail.
    const std::string text = CleanVTKMessage(callData ? static_cast<const char*>(callData) : "");
    if (this->FirstErrorWarning.empty() &&
        (text.find("Error") != std::string::npos || text.find("error") != std::string::npos))
    {
      this->FirstErrorWarning = text;
    }
    return;
  }
  if (event != vtkCommand::ErrorEvent || this->HasError)
  {
    return; // only the first error explains the failure
  }
  this->HasError = true;
  this->FirstError = CleanVTKMessage(callData ? static_cast<const char*>(callData) : "");
  if (this->FirstError.empty())
  {
    this->FirstError = "unreadable file";
  }
}

std::string CleanVTKMessage(const std::string& message)
{
  // vtkErrorMacro text reads "ERROR: In FILE, line N\nCLASS (0xADDR): the message".
  std::string text = message;
  const auto object = text.find("): ");
  if ((text.compare(0, 6, "ERROR:") == 0 || text.compare(0, 8, "Warning:") == 0) &&
      object != std::string::npos)
  {
    text = text.substr(object + 3);
  }
  text = OneLine(text);
  while (!text.empty() && (text.back() == '.' || text.back() == ' '))
  {
    text.pop_back();
  }
  return text;
}

// The sanitizer runtimes write their reports to descriptor 2 by default: while stderr is
// captured, a report would land in the capture file and vanish with the process (the sanitized
// suite once halted inside a PLY test with no report). Where ASan is linked, its reports go to
// the real stderr while stderr is quiet (weak: absent otherwise). GCC's UBSan is a runtime of
// its own whose report file cannot be pointed elsewhere this way (it closes a descriptor set
// for it); Utilities/test.sh --sanitize gives UBSan a log_path instead.
extern "C" void __sanitizer_set_report_fd(void* fd) __attribute__((weak));

namespace
{
bool SanitizerLogsToFile()
{
  const char* options = std::getenv("ASAN_OPTIONS");
  return options && std::strstr(options, "log_path"); // reports go to a file chosen already
}

void ReportSanitizerTo(int fd)
{
  static const bool toFile = SanitizerLogsToFile();
  if (__sanitizer_set_report_fd && !toFile)
  {
    __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<std::intptr_t>(fd)));
  }
}

std::mutex QuietMutex;
int QuietDepth = 0;
int SavedStderr = -1;
std::FILE* Capture = nullptr;
}

QuietStderr::QuietStderr()
{
  std::lock_guard<std::mutex> lock(QuietMutex);
  if (QuietDepth++ > 0 || std::getenv("PVG_DEBUG_IO"))
  {
    return;
  }
  std::cerr.flush();
  std::fflush(stderr);
  Capture = std::tmpfile();
  if (Capture)
  {
    SavedStderr = ::dup(2);
    ReportSanitizerTo(SavedStderr);
    ::dup2(::fileno(Capture), 2);
  }
}

QuietStderr::~QuietStderr()
{
  std::lock_guard<std::mutex> lock(QuietMutex);
  if (--QuietDepth > 0 || SavedStderr < 0)
  {
    return;
  }
  std::cerr.flush();
  std::fflush(stderr);
  ::dup2(SavedStderr, 2);
  ReportSanitizerTo(2);
  ::close(SavedStderr);
  SavedStderr = -1;
  std::fclose(Capture);
  Capture = nullptr;
}

std::string QuietStderr::Text() const
{
  std::lock_guard<std::mutex> lock(QuietMutex);
  if (!Capture)
  {
    return {};
  }
  std::cerr.flush();
  std::fflush(stderr);
  // Writes went through descriptor 2, not through the FILE: read the descriptor's file.
  const int fd = ::fileno(Capture);
  std::string text;
  char buffer[4096];
  off_t offset = 0;
  ssize_t n;
  while ((n = ::pread(fd, buffer, sizeof(buffer), offset)) > 0 && text.size() < (1 << 20))
  {
    text.append(buffer, static_cast<std::size_t>(n));
    offset += n;
  }
  return text;
}

ErrorCatcher::ErrorCatcher(vtkObject* object)
  : Object(object)
{
  this->ErrorTag = object->AddObserver(vtkCommand::ErrorEvent, this->Collector);
  this->WarningTag = object->AddObserver(vtkCommand::WarningEvent, this->Collector);
}

ErrorCatcher::ErrorCatcher(vtkXMLReader* reader)
  : ErrorCatcher(static_cast<vtkObject*>(reader))
{
  // The XML parser reports to its own observers, which the reader forwards to these.
  reader->SetReaderErrorObserver(this->Collector);
  reader->SetParserErrorObserver(this->Collector);
  this->IsXMLReader = true;
}

ErrorCatcher::~ErrorCatcher()
{
  this->Object->RemoveObserver(this->ErrorTag);
  this->Object->RemoveObserver(this->WarningTag);
  if (this->IsXMLReader)
  {
    auto* reader = static_cast<vtkXMLReader*>(this->Object.Get());
    reader->SetReaderErrorObserver(nullptr);
    reader->SetParserErrorObserver(nullptr);
  }
}
}
