// Objects shared by name among the components of one scope (docs/crowds.md#one-crowd-per-trial):
// a trial's agents (the crowd its pedestrians step together in), or one configuration's
// factories (read-only data built once, such as the wall segments). No globals: the scope owns
// the store and hands it to its components.
#pragma once

#include <map>
#include <memory>
#include <string>

namespace hrisim {

class SharedObjects {
 public:
  // The object stored under `key`, made by make() on first use. One key holds one type.
  template <typename T, typename Make>
  std::shared_ptr<T> GetOrMake(const std::string& key, Make&& make) {
    auto it = objects_.find(key);
    if (it == objects_.end()) it = objects_.emplace(key, std::shared_ptr<void>(make())).first;
    return std::static_pointer_cast<T>(it->second);
  }

 private:
  std::map<std::string, std::shared_ptr<void>> objects_;
};

// The object `store` holds under `key` (made by make() on first use), or without a store a fresh
// make(): what a component's factory shares with the configuration's others when it has one.
// make() returns a new T.
template <typename T, typename Make>
std::shared_ptr<const T> SharedOrMade(SharedObjects* store, const std::string& key, Make&& make) {
  return store ? std::shared_ptr<const T>(store->GetOrMake<T>(key, make)) : std::shared_ptr<const T>(make());
}

}  // namespace hrisim
