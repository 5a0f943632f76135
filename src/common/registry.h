// One plugin mechanism for every family chosen by name from scenario files (robot controllers,
// human behaviours, global planners, cost models, velocity modes, action selectors), in the
// navigation2 manner: a small interface per family, one registry per family, one line per entry
// (docs/architecture.md). Entries carry a description and their parameters, which `hrisim list`
// prints and the parsers read (common/params.h), so the two cannot drift.
//
// A registry starts empty. Each family's folder has a builtin.cpp whose RegisterBuiltIn…(Registry&)
// adds its built-in entries; hrisim::RegisterBuiltIns() (agents/components.h) calls them all, once,
// from main (src/cli/main.cpp, the test main, a user's own). A program may Add more at run time,
// before loading a scenario that names them. Lookups may run on several threads at once.
#pragma once

#include <mutex>
#include <shared_mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace hrisim {

// A declared parameter, as `hrisim list` shows it.
struct ParamInfo {
  std::string name;
  std::string default_value;  // as it would be written in YAML
  std::string unit;           // "s", "m", "m/s", "" for none
  std::string description;    // one line; cites the thesis section it comes from
};

template <typename Factory>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string description;  // one line
    std::vector<ParamInfo> params;
    Factory make;
  };

  explicit Registry(std::string family) : family_(std::move(family)) {}
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  const std::string& family() const { return family_; }

  // Throws std::invalid_argument if the name is empty or taken.
  void Add(Entry entry) {
    std::unique_lock lock(mutex_);
    if (entry.name.empty()) throw std::invalid_argument(family_ + ": an entry needs a name");
    for (const Entry& e : entries_)
      if (e.name == entry.name) throw std::invalid_argument(family_ + " '" + entry.name + "' is already registered");
    entries_.push_back(std::move(entry));
  }

  // A copy (the list may grow while it is used). Throws std::invalid_argument naming the
  // family and listing the known names.
  Entry Find(const std::string& name) const {
    std::shared_lock lock(mutex_);
    for (const Entry& e : entries_)
      if (e.name == name) return e;
    if (entries_.empty())
      throw std::invalid_argument("unknown " + family_ + " '" + name + "': no " + family_ +
                                  " is registered (a program linking hrisim calls hrisim::RegisterBuiltIns() first)");
    throw std::invalid_argument("unknown " + family_ + " '" + name + "'; known: " + KnownLocked());
  }

  std::vector<std::string> Names() const {
    std::shared_lock lock(mutex_);
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }

  // A copy: entries never change once added, but the list may grow while it is read.
  std::vector<Entry> Entries() const {
    std::shared_lock lock(mutex_);
    return entries_;
  }

 private:
  std::string KnownLocked() const {
    std::string out;
    for (const Entry& e : entries_) out += (out.empty() ? "" : ", ") + e.name;
    return out;
  }

  std::string family_;
  mutable std::shared_mutex mutex_;
  std::vector<Entry> entries_;  // in registration order: built-in ones first
};

// What `hrisim list` prints for one family.
struct FamilyListing {
  std::string key;     // how `hrisim list KEY` names it, e.g. "cost_models"
  std::string family;  // as errors name it, e.g. "cost model"
  struct Item {
    std::string name;
    std::string description;
    std::vector<ParamInfo> params;
  };
  std::vector<Item> items;
};

template <typename Factory>
FamilyListing ListFamily(std::string key, const Registry<Factory>& registry) {
  FamilyListing out{std::move(key), registry.family(), {}};
  for (const auto& e : registry.Entries()) out.items.push_back({e.name, e.description, e.params});
  return out;
}

// The text `hrisim list` prints: per family its entries, and per entry its parameters as
// `name = default  unit  description`; with names_only just the names, one per line.
std::string FormatFamilies(const std::vector<FamilyListing>& families, bool names_only = false);

}  // namespace hrisim
