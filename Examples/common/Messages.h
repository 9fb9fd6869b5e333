/**
 * Messages: VTK's errors and warnings as the programs report them, one line each.
 *
 * MessageLog is a program's vtkOutputWindow: it keeps the errors (the first becomes the
 * program's error message, with context: which file, which frame), writes each warning to
 * stderr as one line "PROGRAM: warning: what" unless quiet, and drops debug text. A program
 * that may not ask for every error (an interactive one) also echoes them as they come.
 * ErrorCatcher takes the errors of one object instead, for its owner to report.
 */
#ifndef SurfaceTracking_Messages_h
#define SurfaceTracking_Messages_h

#include "vtkCommand.h"
#include "vtkOutputWindow.h"

#include <filesystem>
#include <string>
#include <vector>

namespace surftrack_common
{
/// VTK's message text, "ERROR: In file.cxx, line 42\nvtkClass (0x1234): what\n\n...", as
/// "what": the header line, the object description and anything after the first line (such as
/// the vtkInformation dump of an executive's "returned failure") are dropped.
std::string OneLine(const char* text);

/// 'path', for messages.
std::string Quoted(const std::filesystem::path& path);

/// A number as the stream prints it (6 significant digits), for messages.
std::string Number(double value);

class MessageLog : public vtkOutputWindow
{
public:
  static MessageLog* New();
  vtkTypeMacro(MessageLog, vtkOutputWindow);

  /// A new log, made VTK's output window (vtkLogger's own stderr output is switched off, so
  /// that every message goes through it); the name prefixes the warnings.
  static MessageLog* Install(const std::string& program);
  /// The installed log, or null.
  static MessageLog* Installed();

  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char* text) override;
  void DisplayGenericWarningText(const char* text) override;
  void DisplayDebugText(const char*) override {}
  void DisplayText(const char* text) override;

  bool HasErrors() const { return !this->Errors.empty(); }

  /// "context: first error" (or the context alone), and forget the errors.
  std::string Take(const std::string& context);

  std::string Program = "surftrack";
  bool Quiet = false;
  /// Also write each error to stderr as it comes, "PROGRAM: VTK error: what" (unless quiet).
  bool EchoErrors = false;

protected:
  MessageLog() = default;
  ~MessageLog() override = default;

private:
  MessageLog(const MessageLog&) = delete;
  void operator=(const MessageLog&) = delete;
  void Warn(const char* text);

  std::vector<std::string> Errors;
};

/// Catches the errors of the VTK objects it observes instead of letting them reach the output
/// window, so that the owner can report them with context (which file, which frame).
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* callData) override;
  bool Failed() const { return !this->First.empty(); }
  /// The first error, one line.
  std::string First;
};
}

#endif
