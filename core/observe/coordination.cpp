#include "observe/coordination.hpp"

namespace jam::core {

Coordination coordination(std::int64_t n,
                          const std::vector<std::pair<std::int32_t, std::int32_t>>& contacts,
                          int minimum_contacts, std::vector<char>* load_bearing) {
  Coordination out;
  if (n <= 0) {
    if (load_bearing != nullptr) {
      load_bearing->clear();
    }
    return out;
  }
  const auto count = static_cast<std::size_t>(n);
  std::vector<std::int32_t> degree(count, 0), first(count + 1, 0), neighbour(2 * contacts.size());
  for (const auto& [a, b] : contacts) {
    ++degree[static_cast<std::size_t>(a)];
    ++degree[static_cast<std::size_t>(b)];
  }
  for (std::size_t i = 0; i < count; ++i) {
    first[i + 1] = first[i] + degree[i];
  }
  std::vector<std::int32_t> fill(first.begin(), first.end() - 1);
  for (const auto& [a, b] : contacts) {
    neighbour[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = b;
    neighbour[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = a;
  }
  out.mean = 2.0 * static_cast<double>(contacts.size()) / static_cast<double>(n);

  std::vector<char> removed(count, 0);
  std::vector<std::int32_t> queue;
  for (std::size_t i = 0; i < count; ++i) {
    if (degree[i] < minimum_contacts) {
      removed[i] = 1;
      queue.push_back(static_cast<std::int32_t>(i));
    }
  }
  // Removing a rattler lowers its neighbours' degrees, which may make them rattlers in turn.
  while (!queue.empty()) {
    const auto g = static_cast<std::size_t>(queue.back());
    queue.pop_back();
    for (std::int32_t k = first[g]; k < first[g + 1]; ++k) {
      const auto b = static_cast<std::size_t>(neighbour[static_cast<std::size_t>(k)]);
      if (removed[b]) {
        continue;
      }
      if (--degree[b] < minimum_contacts) {
        removed[b] = 1;
        queue.push_back(static_cast<std::int32_t>(b));
      }
    }
  }
  std::int64_t kept = 0, kept_contacts_twice = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!removed[i]) {
      ++kept;
      kept_contacts_twice += degree[i];
    }
  }
  out.non_rattlers = kept;
  out.non_rattler =
      kept > 0 ? static_cast<double>(kept_contacts_twice) / static_cast<double>(kept) : 0.0;
  out.rattler_fraction = 1.0 - static_cast<double>(kept) / static_cast<double>(n);
  if (load_bearing != nullptr) {
    load_bearing->resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      (*load_bearing)[i] = removed[i] ? 0 : 1;
    }
  }
  return out;
}

}  // namespace jam::core
