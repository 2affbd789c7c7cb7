#pragma once
// CommandRegistry: every command and sub-command of `braver` in one table ("demo", "run walk",
// "sweep push-map", ...). The top-level help, `braver run --help`, the "valid commands" and
// "valid scenarios" lists, the sweepable scenarios and the docs' command reference are made from
// it. Adding a command is one Add() (builtin_commands.cc for ours; a program of its own may add
// more before it calls RunApp).
//
// A path is one or more words ("run walk"); an entry whose path has children is a group: it runs
// its own function when the next argument names no child (e.g. `sweep FILE.yaml`), or prints its
// children when it has none (e.g. `run`).
#include <deque>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace braver {

struct CommandEntry {
  using Run = std::function<int(const std::vector<std::string>& args)>;  // the arguments after the path
  std::string path{};     // "run walk": words of lower case letters, digits and '-', one space apart
  std::string summary{};  // one line
  Run run{};              // null: a group that only lists its children
  std::string child_kind = "command";  // what its children are called in help and errors ("scenario")
  bool sweepable = false;              // a `braver sweep` point may run it (its --validate checks the flags)
};

class CommandRegistry {
 public:
  // InputError for a malformed or duplicate path, an empty summary or a child of an unknown group.
  const CommandEntry& Add(CommandEntry entry);
  // The entry `args` names: the longest registered path its first words spell; nullptr for none.
  // `used` gets the number of words that path has.
  const CommandEntry* Match(const std::vector<std::string>& args, std::size_t* used) const;
  // Runs the entry `args` names with the remaining arguments; InputError for an unknown word
  // ("unknown scenario 'x'; valid scenarios: ..."). Exceptions of the command pass through.
  int Call(const std::vector<std::string>& args) const;
  // The direct children of `path` ("" for the top level), in registration order.
  std::vector<const CommandEntry*> Children(const std::string& path) const;
  // "demo, run, graph, ...": the children's last words.
  std::string ChildNames(const std::string& path) const;
  // `braver PATH --help` of a group: usage and its children with their summaries.
  void PrintGroupHelp(std::ostream& out, const CommandEntry& group) const;
  const std::deque<CommandEntry>& entries() const { return entries_; }

 private:
  const CommandEntry* Find(const std::string& path) const;
  std::deque<CommandEntry> entries_;
};

// The program's commands: the built-ins (builtin_commands.h) registered on first use.
CommandRegistry& Commands();

}  // namespace braver
