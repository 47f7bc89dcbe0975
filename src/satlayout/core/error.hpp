#pragma once
// Errors that reach the user. InputError names where each bad value is
// (file, line, column, key path), the value and the rule it broke; one error
// may carry several such issues (a validate() reports every broken rule at
// once). The CLI turns it into exit status 2. Anything else that escapes is
// a failure (exit 1).

#include <stdexcept>
#include <string>
#include <vector>

namespace satlayout {

// Where a value sits in an input file. line and column are 1-based; 0 means
// unknown (for example a value given on the command line).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key;  // key path such as "parts[2].mass"
};

// One broken rule: where, the value as written (may be empty) and the rule.
struct InputIssue {
  SourceLocation where;
  std::string value;
  std::string rule;
};

class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string value, std::string rule);
  // At least one issue; what() lists them all, one per line, in this order.
  explicit InputError(std::vector<InputIssue> issues);

  // The first issue's parts (the only one's for a single-issue error).
  const SourceLocation& where() const { return issues_.front().where; }
  const std::string& value() const { return issues_.front().value; }
  const std::string& rule() const { return issues_.front().rule; }
  const std::vector<InputIssue>& issues() const { return issues_; }

 private:
  std::vector<InputIssue> issues_;
};

// A bad command-line value (not from a file): also exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Formats "file:line:column: key = value: rule" leaving out the parts that
// are unknown.
std::string format_input_error(const SourceLocation& where, const std::string& value,
                               const std::string& rule);
std::string format_input_error(const InputIssue& issue);

}  // namespace satlayout
