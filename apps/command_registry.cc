#include "apps/command_registry.h"

#include <cctype>
#include <iostream>

#include "apps/builtin_commands.h"
#include "systems/framework/input_error.h"
#include "systems/framework/named_registry.h"

namespace braver {
namespace {

std::string Parent(const std::string& path) {
  const auto at = path.rfind(' ');
  return at == std::string::npos ? "" : path.substr(0, at);
}

std::string LastWord(const std::string& path) {
  const auto at = path.rfind(' ');
  return at == std::string::npos ? path : path.substr(at + 1);
}

bool WellFormed(const std::string& path) {
  if (path.empty() || path.front() == ' ' || path.back() == ' ' || path.find("  ") != std::string::npos) return false;
  for (char c : path)
    if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == ' ')) return false;
  return true;
}

}  // namespace

const CommandEntry* CommandRegistry::Find(const std::string& path) const {
  for (const auto& e : entries_)
    if (e.path == path) return &e;
  return nullptr;
}

const CommandEntry& CommandRegistry::Add(CommandEntry entry) {
  if (!WellFormed(entry.path)) throw InputError("command path '" + entry.path + "' is malformed: lower case words (letters, digits, '-') one space apart");
  if (Find(entry.path)) throw InputError("command '" + entry.path + "' is registered twice");
  if (entry.summary.empty()) throw InputError("command '" + entry.path + "' needs a one-line summary");
  const std::string parent = Parent(entry.path);
  if (!parent.empty() && !Find(parent)) throw InputError("command '" + entry.path + "': its group '" + parent + "' is not registered");
  entries_.push_back(std::move(entry));
  return entries_.back();
}

std::vector<const CommandEntry*> CommandRegistry::Children(const std::string& path) const {
  std::vector<const CommandEntry*> v;
  for (const auto& e : entries_)
    if (Parent(e.path) == path) v.push_back(&e);
  return v;
}

std::string CommandRegistry::ChildNames(const std::string& path) const {
  std::string s;
  for (const CommandEntry* e : Children(path)) s += (s.empty() ? "" : ", ") + LastWord(e->path);
  return s;
}

const CommandEntry* CommandRegistry::Match(const std::vector<std::string>& args, std::size_t* used) const {
  const CommandEntry* found = nullptr;
  std::string path;
  for (std::size_t i = 0; i < args.size(); ++i) {
    path += (i ? " " : "") + args[i];
    const CommandEntry* e = Find(path);
    if (!e) break;
    found = e;
    *used = i + 1;
  }
  return found;
}

void CommandRegistry::PrintGroupHelp(std::ostream& out, const CommandEntry& g) const {
  std::string kind = g.child_kind;
  for (char& c : kind) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  out << "usage: braver " << g.path << " " << kind << " [options]   (braver " << g.path << " " << kind << " --help for its options)\n\n"
      << g.child_kind << "s:\n";
  for (const CommandEntry* e : Children(g.path)) out << "  " << LastWord(e->path) << "\n      " << e->summary << "\n";
}

int CommandRegistry::Call(const std::vector<std::string>& args) const {
  std::size_t used = 0;
  const CommandEntry* e = Match(args, &used);
  if (!e) throw InputError("unknown command '" + (args.empty() ? std::string() : args[0]) + "'; valid commands: " + ChildNames(""));
  const std::vector<std::string> rest(args.begin() + static_cast<long>(used), args.end());
  if (e->run) return e->run(rest);
  // A group that only lists its children.
  if (rest.empty() || rest[0] == "--help" || rest[0] == "-h") {
    PrintGroupHelp(std::cout, *e);
    return rest.empty() ? 2 : 0;
  }
  throw InputError("unknown " + e->child_kind + " '" + rest[0] + "'; valid " + e->child_kind + "s: " + ChildNames(e->path));
}

CommandRegistry& Commands() { return ProcessRegistry<CommandRegistry>(RegisterBuiltinCommands); }

}  // namespace braver
