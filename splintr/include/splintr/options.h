// Options structs describe themselves to an OptionsVisitor: one call per member with its
// key and one-line documentation. The same description loads YAML (rejecting unknown keys
// and wrong types with file, line and key), dumps fully expanded YAML with comments
// (`splintr config --dump`), and prints JSON. No templates, no macros.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace YAML { class Node; }

namespace splintr {

// Named file paths, e.g. object database entries "exit sign" -> "exit.png". Order kept.
using NamedPaths = std::vector<std::pair<std::string, std::string>>;

class OptionsVisitor {
 public:
  virtual ~OptionsVisitor() = default;
  virtual void Field(const char* key, double* value, const char* doc) = 0;
  virtual void Field(const char* key, int* value, const char* doc) = 0;
  virtual void Field(const char* key, bool* value, const char* doc) = 0;
  virtual void Field(const char* key, std::string* value, const char* doc) = 0;
  virtual void Field(const char* key, std::vector<std::string>* value, const char* doc) = 0;
  virtual void Field(const char* key, NamedPaths* value, const char* doc) = 0;
  // A nested mapping; `body` visits its members.
  virtual void Section(const char* key, const char* doc,
                       const std::function<void(OptionsVisitor&)>& body) = 0;
};

using VisitFn = std::function<void(OptionsVisitor&)>;

// Applies the keys of `node` (a YAML mapping, may be null) to the members `visit` describes.
// Throws InputError naming `file`, the line, the dotted key and the value on an unknown key
// or a wrong type. `prefix` is prepended to keys in messages ("ridges.keypoint").
// `other_keys` are accepted unvisited: sections the caller parses itself.
void ApplyYaml(const YAML::Node& node, const std::string& file, const std::string& prefix,
               const VisitFn& visit, const std::vector<std::string>& other_keys = {});

// Fully expanded YAML text of the members `visit` describes, each with its comment.
std::string DumpYaml(const VisitFn& visit, int indent = 0);

// "file:line" of a YAML node, or just `file` when the node has no position (for messages).
std::string YamlWhere(const std::string& file, const YAML::Node& node);

// For YAML parsed by hand: a null node passes; otherwise throws InputError naming file:line
// and the dotted key when `node` is not a mapping or has a key outside `allowed`.
void CheckYamlKeys(const YAML::Node& node, const std::string& file, const std::string& prefix,
                   const std::vector<std::string>& allowed);

// Throws InputError(file, prefix, "", message) when `message` (a Validate() result) is not empty.
void ThrowIfInvalid(const std::string& message, const std::string& file, const std::string& prefix);

// Validation helpers: empty string when ok, else "key = value: must be ...".
std::string CheckRange(const char* key, double value, double lo, double hi);
std::string CheckPositive(const char* key, double value);
std::string CheckMin(const char* key, int value, int lo);

}  // namespace splintr
