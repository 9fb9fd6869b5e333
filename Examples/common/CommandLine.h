/**
 * CommandLine: the programs' option parser, driven by a table in which each option is named
 * once: its names, its value placeholder, its help text, where its value goes (the default is
 * read from there, so the help prints it from the value itself), and how the value is checked.
 * The --help text is generated from the same table.
 *
 * The command line accepts "--name value" and "--name=value"; a value that looks like an option
 * ("--every --quiet") is a missing value, not a value. Anything not starting with '-' (and a lone
 * "-") is a positional argument. Errors are UsageError: RunProgram() turns them into exit
 * status 2, any other std::exception into exit status 1.
 */
#ifndef SurfaceTracking_CommandLine_h
#define SurfaceTracking_CommandLine_h

#include <climits>
#include <cmath>
#include <deque>
#include <functional>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace surftrack_common
{
/// Bad command line: exit status 2.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Where an option's value goes: its current value (the default, shown by the help) and how to
/// store a new one. Bind() makes one for a variable.
template <typename T>
struct Slot
{
  T Current;
  std::function<void(const T&)> Set;
};

template <typename T>
Slot<T> Bind(T& variable)
{
  return { variable, [&variable](const T& value) { variable = value; } };
}

/// The admitted range of a number option.
struct Bounds
{
  double Low = -HUGE_VAL;
  double High = HUGE_VAL;
  bool LowOpen = false; ///< Low itself is excluded

  static Bounds Any() { return {}; }
  static Bounds AtLeast(double low) { return { low, HUGE_VAL, false }; }
  static Bounds In(double low, double high) { return { low, high, false }; }
  static Bounds Positive() { return { 0.0, HUGE_VAL, true }; }
  bool Contains(double v) const
  {
    return (this->LowOpen ? v > this->Low : v >= this->Low) && v <= this->High;
  }
  /// "at least 1", "in [0, 1]", "greater than 0", ...
  std::string Describe() const;
};

/// Name-value pairs of a choice option, e.g. { {"kanatani", 0}, {"belyaev", 1} }.
using Choices = std::vector<std::pair<std::string, int>>;

/// The names nameOf(0) .. nameOf(count - 1), e.g. of vtkPaperSceneSource::GetSceneName.
Choices ChoicesOf(const char* (*nameOf)(int), int count);

/// The name of `value` among the choices, or "?".
std::string NameOf(const Choices& choices, int value);

/// The choices' names joined by `separator` ("a, b, c"), the last two by `last` when it is
/// given ("a, b or c").
std::string JoinNames(
  const Choices& choices, const std::string& separator = ", ", const std::string& last = "");

/// A number parsed strictly: the whole text, finite (integers: no ERANGE overflow), in bounds.
/// `option` names it in the UsageError.
double ParseReal(const std::string& option, const std::string& text, const Bounds& bounds);
int ParseInteger(const std::string& option, const std::string& text, int low, int high = INT_MAX);

class CommandLine
{
public:
  /// `usage`: the help's text before the options (the usage line and what the program does),
  /// `epilogue`: after them. Both are printed as given.
  CommandLine(std::string usage, std::string epilogue);

  struct Option
  {
    std::vector<std::string> Names; ///< e.g. "-o", "--output"
    std::string Placeholder;        ///< e.g. "DIR"; empty: a flag
    std::string Help;
    std::string Default; ///< "(default VALUE)" in the help; empty: none
    std::function<void(const std::string& name, const std::string& value)> Take;

    /// Describes the default in words, "(default: WORDS)", instead of printing the value (for
    /// sentinel defaults such as "no limit"); an empty text shows none.
    Option& DefaultText(const std::string& words);
    /// Shows "(default VALUE)", for a Custom option.
    Option& DefaultValue(const std::string& value);
  };

  /// A heading in the help ("Input:").
  void Section(const std::string& title);

  /// `names`: one or more names separated by ", ", e.g. "-o, --output".
  Option& Flag(
    const std::string& names, const std::string& help, Slot<bool> slot, bool setTo = true);
  Option& Real(const std::string& names, const std::string& placeholder, const std::string& help,
    Slot<double> slot, const Bounds& bounds = Bounds::Any());
  Option& Integer(const std::string& names, const std::string& placeholder, const std::string& help,
    Slot<int> slot, int low, int high = INT_MAX);
  /// A text, non-empty unless `mayBeEmpty`.
  Option& Text(const std::string& names, const std::string& placeholder, const std::string& help,
    Slot<std::string> slot, bool mayBeEmpty = false);
  /// One of `choices`, by name.
  Option& Choice(const std::string& names, const std::string& placeholder, const std::string& help,
    Slot<int> slot, const Choices& choices);
  /// A comma list of `choices`, each named at most once, e.g. "normal,rigid".
  Option& ChoiceList(const std::string& names, const std::string& placeholder,
    const std::string& help, Slot<std::vector<int>> slot, const Choices& choices);
  /// Anything else: `take(name, value)` checks and stores the value (throws UsageError); the
  /// default, if any, is given with DefaultValue or DefaultText.
  Option& Custom(const std::string& names, const std::string& placeholder, const std::string& help,
    std::function<void(const std::string& name, const std::string& value)> take);
  /// The positional arguments (none admitted when not set); its help row shows `placeholder`.
  void Positional(const std::string& placeholder, const std::string& help,
    std::function<void(const std::string&)> take);

  /// Parses argv[1..argc-1] through the table; throws UsageError.
  void Parse(int argc, char* argv[]);
  /// Whether an option was given (by any of its names) in the last Parse().
  bool Given(const std::string& name) const;

  void PrintHelp(std::ostream& os) const;

private:
  struct Row
  {
    std::string Heading;  ///< a section title row when not empty
    std::string Argument; ///< the left column of a positional row
    std::string Help;
    const Option* Entry = nullptr;
  };
  Option& Add(const std::string& names, const std::string& placeholder, const std::string& help,
    std::string defaultValue,
    std::function<void(const std::string& name, const std::string& value)> take);
  const Option* Find(const std::string& name) const;
  bool LooksLikeOption(const std::string& arg) const;

  std::string Usage;
  std::string Epilogue;
  std::deque<Option> Options; // a deque: Add() hands out references that must stay valid
  std::vector<Row> Rows;
  std::function<void(const std::string&)> TakePositional;
  std::set<const Option*> Seen;
};

/// Runs a program's body and maps its failures to the exit status: a UsageError prints
/// "PROGRAM: error: what" and a pointer to --help, exit status 2; any other std::exception
/// prints "PROGRAM: error: what", exit status 1. Otherwise the body's own status.
int RunProgram(const std::string& program, const std::function<int()>& body);
}

#endif
