#include "Messages.h"

#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

#include <iostream>
#include <regex>
#include <sstream>

namespace surftrack_common
{
std::string OneLine(const char* text)
{
  std::string s = text ? text : "";
  for (const char* header : { "ERROR: In ", "Warning: In ", "Generic Warning: In " })
  {
    if (s.rfind(header, 0) == 0)
    {
      const auto nl = s.find('\n');
      s = nl == std::string::npos ? "" : s.substr(nl + 1);
      break;
    }
  }
  const auto begin = s.find_first_not_of(" \t\n");
  s = begin == std::string::npos ? "" : s.substr(begin);
  s = s.substr(0, s.find('\n'));
  static const std::regex description(R"(^[A-Za-z_][A-Za-z0-9_:]* \([^)]*\): )");
  s = std::regex_replace(s, description, "", std::regex_constants::format_first_only);
  const auto end = s.find_last_not_of(" \t\r");
  return end == std::string::npos ? "" : s.substr(0, end + 1);
}

std::string Quoted(const std::filesystem::path& path)
{
  return "'" + path.string() + "'";
}

std::string Number(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

vtkStandardNewMacro(MessageLog);

MessageLog* MessageLog::Install(const std::string& program)
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<MessageLog> log;
  log->Program = program;
  vtkOutputWindow::SetInstance(log); // holds the reference
  return log;
}

MessageLog* MessageLog::Installed()
{
  return MessageLog::SafeDownCast(vtkOutputWindow::GetInstance());
}

void MessageLog::DisplayErrorText(const char* text)
{
  this->Errors.push_back(OneLine(text));
  if (this->EchoErrors && !this->Quiet)
  {
    std::cerr << this->Program << ": VTK error: " << this->Errors.back() << "\n";
  }
}

void MessageLog::DisplayWarningText(const char* text)
{
  this->Warn(text);
}

void MessageLog::DisplayGenericWarningText(const char* text)
{
  this->Warn(text);
}

void MessageLog::DisplayText(const char* text)
{
  if (!this->Quiet)
  {
    std::cerr << text;
  }
}

std::string MessageLog::Take(const std::string& context)
{
  std::string message = context;
  if (!this->Errors.empty() && !this->Errors.front().empty())
  {
    message += (message.empty() ? "" : ": ") + this->Errors.front();
  }
  this->Errors.clear();
  return message;
}

void MessageLog::Warn(const char* text)
{
  if (!this->Quiet)
  {
    std::cerr << this->Program << ": warning: " << OneLine(text) << "\n";
  }
}

void ErrorCatcher::Execute(vtkObject*, unsigned long, void* callData)
{
  if (this->First.empty())
  {
    this->First = OneLine(static_cast<const char*>(callData));
    this->First = this->First.empty() ? "unknown error" : this->First;
  }
}
}
