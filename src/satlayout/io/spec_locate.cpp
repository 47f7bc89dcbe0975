#include "satlayout/io/spec_locate.hpp"

#include <cstdlib>

namespace satlayout {

SpecNode locate(const SpecNode& root, std::string_view path) {
  SpecNode node = root;
  while (!path.empty()) {
    const std::size_t end = path.find_first_of(".[");
    const std::string_view key = path.substr(0, end);
    path = end == std::string_view::npos ? std::string_view() : path.substr(end);
    if (!key.empty()) {
      const auto child = node.is_map() ? node.find(key) : std::nullopt;
      if (!child) return node;
      node = *child;
    }
    if (path.empty()) break;
    if (path.front() == '.') {
      path.remove_prefix(1);
      continue;
    }
    // "[index]"
    const std::size_t close = path.find(']');
    if (close == std::string_view::npos) return node;
    const std::size_t index = std::strtoull(std::string(path.substr(1, close - 1)).c_str(), nullptr, 10);
    path.remove_prefix(close + 1);
    if (!path.empty() && path.front() == '.') path.remove_prefix(1);
    if (!node.is_sequence() || index >= node.size()) return node;
    node = node.items()[index];
  }
  return node;
}

namespace {

// One issue of a model's validate() at the node of its key.
InputIssue at_source(const SpecNode& root, const InputIssue& issue,
                     const std::function<std::string(const std::string&)>& rename) {
  // Located already (a field that kept its own file line), or in another file.
  if (issue.where.line > 0 || (!issue.where.file.empty() && issue.where.file != root.file())) return issue;
  const std::string key = rename ? rename(issue.where.key) : issue.where.key;
  const SpecNode node = locate(root, key);
  // A field the file leaves to a default (or derives) has no node of its
  // own: name the field and its value at the nearest node there is.
  if (node.key_path() != key && !key.empty())
    return node.issue(key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1) + " = " + issue.value +
                      ": " + issue.rule);
  return node.issue(issue.rule);
}

}  // namespace

void check_at_source(const SpecNode& root, const std::function<void()>& check,
                     const std::function<std::string(const std::string&)>& rename) {
  try {
    check();
  } catch (const InputError& e) {
    std::vector<InputIssue> located;
    for (const auto& issue : e.issues()) located.push_back(at_source(root, issue, rename));
    throw InputError(std::move(located));
  }
}

}  // namespace satlayout
