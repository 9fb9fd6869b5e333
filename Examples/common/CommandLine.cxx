#include "CommandLine.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace surftrack_common
{
namespace
{
/// Width of the help: the option column, then the text from HelpColumn on, up to HelpWidth.
constexpr std::size_t HelpColumn = 29;
constexpr std::size_t HelpWidth = 88;

/// A bound or a default as a person writes it: integral values without a fraction, others as
/// the stream prints them (6 significant digits).
std::string Format(double v)
{
  std::ostringstream text;
  if (v == std::floor(v) && std::abs(v) < 1e15)
  {
    text << static_cast<long long>(v);
  }
  else
  {
    text << v;
  }
  return text.str();
}

std::vector<std::string> Split(const std::string& text, const std::string& separator)
{
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (std::size_t end; (end = text.find(separator, begin)) != std::string::npos;)
  {
    parts.push_back(text.substr(begin, end - begin));
    begin = end + separator.size();
  }
  parts.push_back(text.substr(begin));
  return parts;
}

/// The value named `name` among the choices; a UsageError of `option` otherwise.
int ValueOf(const Choices& choices, const std::string& option, const std::string& name)
{
  for (const auto& choice : choices)
  {
    if (choice.first == name)
    {
      return choice.second;
    }
  }
  throw UsageError(option + ": unknown value '" + name + "' (one of: " + JoinNames(choices) + ")");
}

/// `left` in the option column and `text` word-wrapped beside it.
void PrintRow(std::ostream& os, const std::string& left, const std::string& text)
{
  std::string line = "  " + left;
  const auto breakLine = [&]() {
    os << line << "\n";
    line.clear();
  };
  if (line.size() + 1 >= HelpColumn)
  {
    breakLine();
  }
  bool first = true;
  std::istringstream words(text);
  for (std::string word; words >> word; first = false)
  {
    if (!first && line.size() + 1 + word.size() > HelpWidth)
    {
      breakLine();
      first = true;
    }
    line.resize(std::max(line.size(), first ? HelpColumn : line.size()), ' ');
    line += (first ? "" : " ") + word;
  }
  breakLine();
}
}

std::string Bounds::Describe() const
{
  const bool low = std::isfinite(this->Low);
  const bool high = std::isfinite(this->High);
  if (low && high)
  {
    return std::string("in ") + (this->LowOpen ? "(" : "[") + Format(this->Low) + ", " +
      Format(this->High) + "]";
  }
  if (low)
  {
    return (this->LowOpen ? "greater than " : "at least ") + Format(this->Low);
  }
  return high ? "at most " + Format(this->High) : "a number";
}

Choices ChoicesOf(const char* (*nameOf)(int), int count)
{
  Choices choices;
  for (int v = 0; v < count; ++v)
  {
    choices.emplace_back(nameOf(v), v);
  }
  return choices;
}

std::string NameOf(const Choices& choices, int value)
{
  for (const auto& choice : choices)
  {
    if (choice.second == value)
    {
      return choice.first;
    }
  }
  return "?";
}

std::string JoinNames(const Choices& choices, const std::string& separator, const std::string& last)
{
  std::string names;
  for (std::size_t i = 0; i < choices.size(); ++i)
  {
    const bool isLast = i + 1 == choices.size() && !last.empty();
    names += (i == 0 ? "" : isLast ? last : separator) + choices[i].first;
  }
  return names;
}

double ParseReal(const std::string& option, const std::string& text, const Bounds& bounds)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
  {
    throw UsageError(option + " needs a number, not '" + text + "'");
  }
  if (!bounds.Contains(v))
  {
    throw UsageError(option + " must be " + bounds.Describe() + ", not " + text);
  }
  return v;
}

int ParseInteger(const std::string& option, const std::string& text, int low, int high)
{
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
  {
    throw UsageError(option + " needs an integer, not '" + text + "'");
  }
  if (v < low || v > high)
  {
    const Bounds bounds = high == INT_MAX ? Bounds::AtLeast(low) : Bounds::In(low, high);
    throw UsageError(option + " must be " + bounds.Describe() + ", not " + text);
  }
  return static_cast<int>(v);
}

CommandLine::Option& CommandLine::Option::DefaultText(const std::string& words)
{
  this->Default = words.empty() ? "" : "(default: " + words + ")";
  return *this;
}

CommandLine::Option& CommandLine::Option::DefaultValue(const std::string& value)
{
  this->Default = value.empty() ? "" : "(default " + value + ")";
  return *this;
}

CommandLine::CommandLine(std::string usage, std::string epilogue)
  : Usage(std::move(usage))
  , Epilogue(std::move(epilogue))
{
}

void CommandLine::Section(const std::string& title)
{
  this->Rows.push_back({ title, "", "", nullptr });
}

CommandLine::Option& CommandLine::Add(const std::string& names, const std::string& placeholder,
  const std::string& help, std::string defaultValue,
  std::function<void(const std::string& name, const std::string& value)> take)
{
  Option option;
  option.Names = Split(names, ", ");
  option.Placeholder = placeholder;
  option.Help = help;
  option.Take = std::move(take);
  option.DefaultValue(defaultValue);
  this->Options.push_back(std::move(option));
  this->Rows.push_back({ "", "", "", &this->Options.back() });
  return this->Options.back();
}

CommandLine::Option& CommandLine::Flag(
  const std::string& names, const std::string& help, Slot<bool> slot, bool setTo)
{
  return this->Add(names, "", help, "",
    [set = std::move(slot.Set), setTo](const std::string&, const std::string&) { set(setTo); });
}

CommandLine::Option& CommandLine::Real(const std::string& names, const std::string& placeholder,
  const std::string& help, Slot<double> slot, const Bounds& bounds)
{
  return this->Add(names, placeholder, help,
    std::isfinite(slot.Current) ? Format(slot.Current) : "",
    [set = std::move(slot.Set), bounds](
      const std::string& name, const std::string& value) { set(ParseReal(name, value, bounds)); });
}

CommandLine::Option& CommandLine::Integer(const std::string& names, const std::string& placeholder,
  const std::string& help, Slot<int> slot, int low, int high)
{
  return this->Add(names, placeholder, help, std::to_string(slot.Current),
    [set = std::move(slot.Set), low, high](const std::string& name, const std::string& value) {
      set(ParseInteger(name, value, low, high));
    });
}

CommandLine::Option& CommandLine::Text(const std::string& names, const std::string& placeholder,
  const std::string& help, Slot<std::string> slot, bool mayBeEmpty)
{
  return this->Add(names, placeholder, help, slot.Current,
    [set = std::move(slot.Set), mayBeEmpty](const std::string& name, const std::string& value) {
      if (value.empty() && !mayBeEmpty)
      {
        throw UsageError(name + " needs a value");
      }
      set(value);
    });
}

CommandLine::Option& CommandLine::Choice(const std::string& names, const std::string& placeholder,
  const std::string& help, Slot<int> slot, const Choices& choices)
{
  const std::string current = NameOf(choices, slot.Current);
  return this->Add(names, placeholder, help, current == "?" ? "" : current,
    [set = std::move(slot.Set), choices](
      const std::string& name, const std::string& value) { set(ValueOf(choices, name, value)); });
}

CommandLine::Option& CommandLine::ChoiceList(const std::string& names,
  const std::string& placeholder, const std::string& help, Slot<std::vector<int>> slot,
  const Choices& choices)
{
  std::string current;
  for (int value : slot.Current)
  {
    current += (current.empty() ? "" : ",") + NameOf(choices, value);
  }
  return this->Add(names, placeholder, help, current,
    [set = std::move(slot.Set), choices](const std::string& name, const std::string& list) {
      std::vector<int> values;
      std::stringstream items(list);
      for (std::string item; std::getline(items, item, ',');)
      {
        const int value = ValueOf(choices, name, item);
        if (std::find(values.begin(), values.end(), value) != values.end())
        {
          throw UsageError(name + " lists '" + item + "' twice");
        }
        values.push_back(value);
      }
      if (values.empty() || list.back() == ',')
      {
        throw UsageError(name + " needs a name or a comma list of them");
      }
      set(values);
    });
}

CommandLine::Option& CommandLine::Custom(const std::string& names, const std::string& placeholder,
  const std::string& help,
  std::function<void(const std::string& name, const std::string& value)> take)
{
  return this->Add(names, placeholder, help, "", std::move(take));
}

void CommandLine::Positional(const std::string& placeholder, const std::string& help,
  std::function<void(const std::string&)> take)
{
  this->TakePositional = std::move(take);
  this->Rows.push_back({ "", placeholder, help, nullptr });
}

const CommandLine::Option* CommandLine::Find(const std::string& name) const
{
  for (const Option& option : this->Options)
  {
    if (std::find(option.Names.begin(), option.Names.end(), name) != option.Names.end())
    {
      return &option;
    }
  }
  return nullptr;
}

bool CommandLine::LooksLikeOption(const std::string& arg) const
{
  return arg.rfind("--", 0) == 0 || (arg.size() > 1 && arg[0] == '-' && this->Find(arg));
}

void CommandLine::Parse(int argc, char* argv[])
{
  this->Seen.clear();
  for (int i = 1; i < argc; ++i)
  {
    std::string name = argv[i];
    if (name.size() < 2 || name[0] != '-')
    {
      if (!this->TakePositional)
      {
        throw UsageError("unexpected argument '" + name + "'");
      }
      this->TakePositional(name);
      continue;
    }
    // "--name=value" or "--name value".
    std::string value;
    bool hasInline = false;
    const auto eq = name.find('=');
    if (name.rfind("--", 0) == 0 && eq != std::string::npos)
    {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      hasInline = true;
    }
    const Option* option = this->Find(name);
    if (!option)
    {
      throw UsageError("unknown option '" + name + "'");
    }
    this->Seen.insert(option);
    if (option->Placeholder.empty())
    {
      if (hasInline)
      {
        throw UsageError(name + " takes no value");
      }
    }
    else if (!hasInline)
    {
      // A missing value, not an option taken as one: "--every --quiet" is an error.
      if (i + 1 >= argc || this->LooksLikeOption(argv[i + 1]))
      {
        throw UsageError(name + " needs a value");
      }
      value = argv[++i];
    }
    option->Take(name, value);
  }
}

bool CommandLine::Given(const std::string& name) const
{
  const Option* option = this->Find(name);
  return option && this->Seen.count(option) > 0;
}

void CommandLine::PrintHelp(std::ostream& os) const
{
  os << this->Usage;
  for (const Row& row : this->Rows)
  {
    if (!row.Heading.empty())
    {
      os << "\n" << row.Heading << "\n";
    }
    else if (!row.Entry)
    {
      PrintRow(os, row.Argument, row.Help);
    }
    else
    {
      const Option& o = *row.Entry;
      std::string left;
      for (const std::string& name : o.Names)
      {
        left += (left.empty() ? "" : ", ") + name;
      }
      left += o.Placeholder.empty() ? "" : " " + o.Placeholder;
      PrintRow(os, left, o.Help + (o.Default.empty() ? "" : " " + o.Default));
    }
  }
  os << (this->Epilogue.empty() ? "" : "\n") << this->Epilogue;
}

int RunProgram(const std::string& program, const std::function<int()>& body)
{
  try
  {
    return body();
  }
  catch (const UsageError& e)
  {
    std::cerr << program << ": error: " << e.what() << "\n"
              << "Run '" << program << " --help' for the options.\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 1;
  }
}
}
