#pragma once
// NamedRegistry<Entry>: the one shape of every extension point's registry (observers,
// experiments, commands, robots, benchmark scenarios). An Entry is a struct with at least
//   std::string name;      // lower case letters, digits, '_' and '-', starting with a letter
//   std::string summary;   // one line, for help texts and the docs
// Entries keep their registration order (the order users see them in). Adding a thing is one
// Register() call; every list a user sees is made from entries(), never typed again.
#include <cctype>
#include <deque>
#include <string>
#include <vector>

#include "systems/framework/input_error.h"

namespace braver {

// The process's one registry of type R, made and filled by `fill` on first use and never
// destroyed (usable during static destruction): what Observers(), Experiments() and Commands()
// return. A program adds its own entries to it before it uses them.
template <class R, class Fill>
R& ProcessRegistry(Fill fill) {
  static R* registry = [&fill] {
    auto* r = new R;
    fill(*r);
    return r;
  }();
  return *registry;
}

template <class Entry>
class NamedRegistry {
 public:
  // `what` names the kind of entry in errors, e.g. "observer".
  explicit NamedRegistry(std::string what) : what_(std::move(what)) {}

  // InputError on a malformed or duplicate name or an empty summary.
  const Entry& Register(Entry entry) {
    const std::string& n = entry.name;
    bool ok = !n.empty() && std::islower(static_cast<unsigned char>(n[0]));
    for (char c : n) ok = ok && (std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_' || c == '-');
    if (!ok) throw InputError(what_ + " name '" + n + "' is malformed: use lower case letters, digits, '_' or '-', starting with a letter");
    if (Find(n)) throw InputError(what_ + " '" + n + "' is registered twice");
    if (entry.summary.empty()) throw InputError(what_ + " '" + n + "' needs a one-line summary");
    entries_.push_back(std::move(entry));
    return entries_.back();
  }
  // nullptr when unknown.
  const Entry* Find(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  // InputError naming `name` and listing the known ones when unknown.
  const Entry& Get(const std::string& name) const {
    if (const Entry* e = Find(name)) return *e;
    throw InputError("unknown " + what_ + " '" + name + "'; known: " + Names(", "));
  }
  std::vector<std::string> NameList() const {
    std::vector<std::string> v;
    for (const auto& e : entries_) v.push_back(e.name);
    return v;
  }
  std::string Names(const std::string& separator) const {
    std::string s;
    for (const auto& e : entries_) s += (s.empty() ? "" : separator) + e.name;
    return s;
  }
  // References to entries stay valid when more are registered (a deque).
  const std::deque<Entry>& entries() const { return entries_; }
  const std::string& what() const { return what_; }

 private:
  std::string what_;
  std::deque<Entry> entries_;
};

}  // namespace braver
