// Options structs describe themselves to an OptionsVisitor: one call per member with its
// key and one-line documentation (Drake's `Visit(DRAKE_NVP(x))` in our words). The same
// description loads YAML (rejecting unknown keys and wrong types with file, line and key),
// dumps fully expanded YAML with comments (`config --dump`), and checks ranges with the
// line of the offending key. No macros; one visit per struct.
//
//   struct FooOptions {
//     double gain = 2.0;                 // 1/s, [0, 20]
//     void Visit(common::OptionsVisitor& v) { v.Field("gain", &gain, "1/s, [0, 20]"); }
//     std::string Validate() const { return common::CheckRange("gain", gain, 0, 20); }
//   };
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace YAML { class Node; }

namespace common {

// Named file paths, e.g. object database entries "exit sign" -> "exit.png". Order kept.
using NamedPaths = std::vector<std::pair<std::string, std::string>>;

class OptionsVisitor;
using VisitFn = std::function<void(OptionsVisitor&)>;

// A list of mappings (e.g. a plan's corridors): its size, a resize for loading, and a
// visit of item i.
struct ItemsAccess {
  std::function<size_t()> size;
  std::function<void(size_t)> resize;
  std::function<void(size_t, OptionsVisitor&)> visit;
};

class OptionsVisitor {
 public:
  virtual ~OptionsVisitor() = default;
  virtual void Field(const char* key, double* value, const char* doc) = 0;
  virtual void Field(const char* key, float* value, const char* doc) = 0;
  virtual void Field(const char* key, int* value, const char* doc) = 0;
  virtual void Field(const char* key, bool* value, const char* doc) = 0;
  virtual void Field(const char* key, std::string* value, const char* doc) = 0;
  virtual void Field(const char* key, std::vector<std::string>* value, const char* doc) = 0;
  virtual void Field(const char* key, std::vector<double>* value, const char* doc) = 0;
  // A list of number lists, e.g. polyline points [[x, y], ...].
  virtual void Field(const char* key, std::vector<std::vector<double>>* value, const char* doc) = 0;
  virtual void Field(const char* key, NamedPaths* value, const char* doc) = 0;
  // One of `names` (an enum's value is its index): loads from and dumps as the name.
  virtual void Choice(const char* key, int* index, const std::vector<const char*>& names, const char* doc) = 0;
  // A nested mapping; `body` visits its members.
  virtual void Section(const char* key, const char* doc, const VisitFn& body) = 0;
  // A list of mappings, each visited by `items.visit(i, visitor)`.
  virtual void Items(const char* key, const char* doc, const ItemsAccess& items) = 0;
};

// An enum member through Choice(): `names[i]` names the enum value i.
template <typename E>
void VisitEnum(OptionsVisitor& v, const char* key, E* value, const std::vector<const char*>& names,
               const char* doc) {
  int index = static_cast<int>(*value);
  v.Choice(key, &index, names, doc);
  *value = static_cast<E>(index);
}

// A std::vector<T> of structs with Visit(OptionsVisitor&) through Items().
template <typename T>
void VisitList(OptionsVisitor& v, const char* key, std::vector<T>* items, const char* doc) {
  v.Items(key, doc,
          ItemsAccess{[items] { return items->size(); }, [items](size_t n) { items->resize(n); },
                      [items](size_t i, OptionsVisitor& iv) { (*items)[i].Visit(iv); }});
}

// The line (1-based) of every key a load read, by dotted key ("webcam.width",
// "corridors[2].points"), so range errors found after loading can name their line.
using YamlLines = std::map<std::string, int>;

// Applies the keys of `node` (a YAML mapping, may be null) to the members `visit` describes.
// Throws InputError naming `file`, the line, the dotted key and the value on an unknown key
// or a wrong type. `prefix` is prepended to keys in messages ("ridges.keypoint").
// `other_keys` are accepted unvisited: sections the caller parses itself. `lines`, when
// given, receives the line of every key read.
void ApplyYaml(const YAML::Node& node, const std::string& file, const std::string& prefix,
               const VisitFn& visit, const std::vector<std::string>& other_keys = {},
               YamlLines* lines = nullptr);

// Fully expanded YAML text of the members `visit` describes, each with its comment.
std::string DumpYaml(const VisitFn& visit, int indent = 0);

// Parses a YAML file; throws InputError naming the file and line on a syntax error and the
// file when it cannot be read. Every document is also checked as a whole (CheckYamlDocument).
YAML::Node ReadYamlFile(const std::string& path);
// Parses YAML text; `source` names it in errors. Checked as ReadYamlFile's.
YAML::Node ParseYaml(const std::string& text, const std::string& source);
// ReadYamlFile for a file that must hold one mapping: an empty file is an empty mapping; a
// scalar or a list is an InputError ("expected a mapping").
YAML::Node ReadYamlMapping(const std::string& path);

// The most nodes a YAML document may hold, aliases counted at every use: 10^6, ours (the
// largest shipped file, a floor plan, has < 10^4; an alias bomb is refused, not expanded).
constexpr size_t kMaxYamlNodes = 1000000;
// Throws InputError naming `source`:line and the dotted key for what yaml-cpp accepts silently:
// a key given twice in one mapping (yaml-cpp keeps the first), a key that is a list or a
// mapping, or more than kMaxYamlNodes nodes. ParseYaml and ReadYamlFile call it.
void CheckYamlDocument(const YAML::Node& root, const std::string& source);

// A path read from YAML file `file`: a relative path names a file beside it and becomes
// absolute (so an expanded dump loads from anywhere); absolute paths, empty paths and paths
// from text that is not a file ("<arguments>") stay as given. NamedPaths fields resolve so.
std::string ResolveBeside(const std::string& file, const std::string& path);

// "file:line" of a YAML node, or just `file` when the node has no position (for messages).
std::string YamlWhere(const std::string& file, const YAML::Node& node);

// For YAML parsed by hand: a null node passes; otherwise throws InputError naming file:line
// and the dotted key when `node` is not a mapping or has a key outside `allowed`.
void CheckYamlKeys(const YAML::Node& node, const std::string& file, const std::string& prefix,
                   const std::vector<std::string>& allowed);

// Throws InputError when `message` (a Validate() result, "key = value: problem") is not
// empty. The error names `file`, with the line of `prefix.key` when `lines` has it.
void ThrowIfInvalid(const std::string& message, const std::string& file, const std::string& prefix,
                    const YamlLines* lines = nullptr);

// Loads `visit`'s members from `node`, then validates: ApplyYaml + ThrowIfInvalid with the
// lines of the keys read. `validate` returns a Validate() message.
void LoadValidated(const YAML::Node& node, const std::string& file, const std::string& prefix,
                   const VisitFn& visit, const std::function<std::string()>& validate,
                   const std::vector<std::string>& other_keys = {});

// `overlay`'s keys over `base`'s (both mappings), recursively for mappings: an overlay's value
// replaces the base's, except that two mappings merge key by key (profile overlays, issue 13).
void MergeYaml(YAML::Node base, const YAML::Node& overlay);

// For keys a load must find (ApplyYaml has no required keys): throws InputError for the first
// of `keys` whose dotted key "prefix.key" is not in `lines`, naming file:line of the mapping
// `prefix` (when the load read it), the dotted key and "missing".
void RequireKeys(const YamlLines& lines, const std::string& file, const std::string& prefix,
                 const std::vector<std::string>& keys);

// Validation helpers: empty string when ok, else "key = value: must be ...". Every range
// check of the project goes through these (NaN fails every check).
std::string CheckRange(const std::string& key, double value, double lo, double hi);
std::string CheckPositive(const std::string& key, double value);
std::string CheckMin(const std::string& key, double value, double lo);
// "key = value: must be a finite number" for NaN and infinities.
std::string CheckFinite(const std::string& key, double value);
// The first non-empty message of `messages` ("" when all are empty).
std::string FirstError(std::initializer_list<std::string> messages);
// `message` with "section." put before its key ("" stays "").
std::string Prefixed(const std::string& section, const std::string& message);

}  // namespace common
