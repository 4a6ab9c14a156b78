#include "common/options.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/format.h"

namespace common {
namespace internal {
namespace {

std::string Joined(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string Scalar(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "<list>";
  if (node.IsMap()) return "<mapping>";
  return "<null>";
}

// Loads YAML keys into the visited members, remembering which keys it knew.
class YamlApplier : public OptionsVisitor {
 public:
  YamlApplier(const YAML::Node& node, std::string file, std::string prefix, const std::vector<std::string>& other_keys,
              YamlLines* lines)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)), known_(other_keys.begin(), other_keys.end()),
        lines_(lines) {}

  void Field(const char* key, double* value, const char*) override {
    if (const YAML::Node n = Get(key)) {
      *value = Convert<double>(n, key, "a number");
      if (!std::isfinite(*value)) Fail(n, key, "must be a finite number");
    }
  }
  void Field(const char* key, float* value, const char*) override {
    if (const YAML::Node n = Get(key)) {
      const double d = Convert<double>(n, key, "a number");
      if (!std::isfinite(d) || std::abs(d) > 3.4e38) Fail(n, key, "must be a finite number");
      *value = static_cast<float>(d);
    }
  }
  void Field(const char* key, int* value, const char*) override {
    if (const YAML::Node n = Get(key)) *value = Convert<int>(n, key, "an integer");
  }
  void Field(const char* key, bool* value, const char*) override {
    if (const YAML::Node n = Get(key)) *value = Convert<bool>(n, key, "true or false");
  }
  void Field(const char* key, std::string* value, const char*) override {
    if (const YAML::Node n = Get(key)) {
      if (!n.IsScalar()) Fail(n, key, "expected a string");
      *value = n.Scalar();
    }
  }
  void Field(const char* key, std::vector<std::string>* value, const char*) override {
    if (const YAML::Node n = Get(key)) {
      if (!n.IsSequence()) Fail(n, key, "expected a list of strings");
      value->clear();
      for (const YAML::Node& item : n) {
        if (!item.IsScalar()) Fail(item, key, "expected a string");
        value->push_back(item.Scalar());
      }
    }
  }
  void Field(const char* key, std::vector<double>* value, const char*) override {
    if (const YAML::Node n = Get(key)) *value = Numbers(n, key);
  }
  void Field(const char* key, std::vector<std::vector<double>>* value, const char*) override {
    if (const YAML::Node n = Get(key)) {
      if (!n.IsSequence()) Fail(n, key, "expected a list of number lists");
      value->clear();
      for (const YAML::Node& item : n) value->push_back(Numbers(item, key));
    }
  }
  void Field(const char* key, NamedPaths* value, const char*) override {
    if (const YAML::Node n = Get(key)) {
      if (!n.IsMap()) Fail(n, key, "expected a mapping of name: path");
      value->clear();
      for (const auto& kv : n) {
        if (!kv.first.IsScalar()) Fail(kv.first, key, "expected a name");
        if (!kv.second.IsScalar()) Fail(kv.second, key, "expected a path");
        value->emplace_back(kv.first.Scalar(), Resolved(kv.second.Scalar()));
      }
    }
  }
  void Choice(const char* key, int* index, const std::vector<const char*>& names, const char*) override {
    if (const YAML::Node n = Get(key)) {
      std::string known;
      for (size_t i = 0; i < names.size(); ++i) {
        if (n.IsScalar() && n.Scalar() == names[i]) {
          *index = static_cast<int>(i);
          return;
        }
        known += (i ? ", " : "") + std::string(names[i]);
      }
      Fail(n, key, "must be one of " + known);
    }
  }
  void Section(const char* key, const char*, const VisitFn& body) override {
    known_.insert(key);
    YAML::Node child;
    if (node_.IsMap() && node_[key]) {
      child = node_[key];
      Remember(key, child);
    }
    ApplyYaml(child, file_, Joined(prefix_, key), body, {}, lines_);
  }
  void Items(const char* key, const char*, const ItemsAccess& items) override {
    if (const YAML::Node n = Get(key)) {
      if (!n.IsSequence()) Fail(n, key, "expected a list of mappings");
      items.resize(n.size());
      for (size_t i = 0; i < n.size(); ++i) {
        const std::string item_prefix = Joined(prefix_, key) + "[" + std::to_string(i) + "]";
        if (lines_) (*lines_)[item_prefix] = n[i].Mark().line + 1;
        if (!n[i].IsMap()) {
          throw InputError(YamlWhere(file_, n[i]), item_prefix, Scalar(n[i]), "expected a mapping");
        }
        ApplyYaml(n[i], file_, item_prefix, [&](OptionsVisitor& v) { items.visit(i, v); }, {}, lines_);
      }
    }
  }

  // Rejects keys that no member claimed.
  void CheckUnknown() const {
    if (!node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : Scalar(kv.first);
      if (!known_.count(key)) throw InputError(YamlWhere(file_, kv.first), Joined(prefix_, key), "", "unknown key");
    }
  }

 private:
  YAML::Node Get(const char* key) {
    known_.insert(key);
    if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node n = node_[key];
    if (!n) return YAML::Node(YAML::NodeType::Undefined);
    if (n.IsNull()) Fail(n, key, "has no value");
    Remember(key, n);
    return n;
  }
  void Remember(const char* key, const YAML::Node& n) {
    if (lines_ && n.Mark().line >= 0) (*lines_)[Joined(prefix_, key)] = n.Mark().line + 1;
  }
  std::vector<double> Numbers(const YAML::Node& n, const char* key) const {
    if (!n.IsSequence()) Fail(n, key, "expected a list of numbers");
    std::vector<double> out;
    for (const YAML::Node& item : n) {
      const double d = Convert<double>(item, key, "a number");
      if (!std::isfinite(d)) Fail(item, key, "must be a finite number");
      out.push_back(d);
    }
    return out;
  }
  // A relative path read from a YAML file names a file beside it: it becomes absolute,
  // relative to the file's folder (as a scenario's `route`), so the expanded YAML loads from
  // anywhere. Text that is not a file ("<arguments>", "inline") leaves paths as given.
  std::string Resolved(const std::string& path) const { return ResolveBeside(file_, path); }
  template <typename T>
  T Convert(const YAML::Node& n, const char* key, const char* expected) const {
    try {
      if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
      return n.as<T>();
    } catch (const YAML::Exception&) {
      Fail(n, key, std::string("expected ") + expected);
    }
  }
  [[noreturn]] void Fail(const YAML::Node& n, const char* key, const std::string& problem) const {
    throw InputError(YamlWhere(file_, n), Joined(prefix_, key), Scalar(n), problem);
  }

  const YAML::Node& node_;
  std::string file_, prefix_;
  std::set<std::string> known_;
  YamlLines* lines_;
};

std::string NumberList(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatShortest(v[i], true);
  return s + "]";
}

// Writes the visited members as commented YAML.
class YamlDumper : public OptionsVisitor {
 public:
  explicit YamlDumper(int indent) : pad_(indent, ' ') {}
  void Field(const char* key, double* v, const char* doc) override { Line(key, FormatShortest(*v, true), doc); }
  void Field(const char* key, float* v, const char* doc) override { Line(key, FormatShortest(*v, true), doc); }
  void Field(const char* key, int* v, const char* doc) override { Line(key, std::to_string(*v), doc); }
  void Field(const char* key, bool* v, const char* doc) override { Line(key, *v ? "true" : "false", doc); }
  void Field(const char* key, std::string* v, const char* doc) override { Line(key, Quoted(*v), doc); }
  void Field(const char* key, std::vector<std::string>* v, const char* doc) override {
    std::string s = "[";
    for (size_t i = 0; i < v->size(); ++i) s += (i ? ", " : "") + Quoted((*v)[i]);
    Line(key, s + "]", doc);
  }
  void Field(const char* key, std::vector<double>* v, const char* doc) override { Line(key, NumberList(*v), doc); }
  void Field(const char* key, std::vector<std::vector<double>>* v, const char* doc) override {
    std::string s = "[";
    for (size_t i = 0; i < v->size(); ++i) s += (i ? ", " : "") + NumberList((*v)[i]);
    Line(key, s + "]", doc);
  }
  void Field(const char* key, NamedPaths* v, const char* doc) override {
    std::string s = "{";
    for (size_t i = 0; i < v->size(); ++i) {
      s += (i ? ", " : "") + Quoted((*v)[i].first) + ": " + Quoted((*v)[i].second);
    }
    Line(key, s + "}", doc);
  }
  void Choice(const char* key, int* index, const std::vector<const char*>& names, const char* doc) override {
    std::string all;
    for (size_t i = 0; i < names.size(); ++i) all += (i ? " | " : "") + std::string(names[i]);
    const bool ok = *index >= 0 && *index < static_cast<int>(names.size());
    Line(key, ok ? names[*index] : "<invalid>", (std::string(doc ? doc : "") + " (" + all + ")").c_str());
  }
  void Section(const char* key, const char* doc, const VisitFn& body) override {
    const std::string inner = DumpYaml(body, static_cast<int>(pad_.size()) + 2);
    out_ << pad_ << key << ":" << (inner.empty() ? " {}" : "");  // an empty section before its comment
    if (doc && *doc) out_ << "  # " << doc;
    out_ << "\n" << inner;
  }
  void Items(const char* key, const char* doc, const ItemsAccess& items) override {
    const size_t n = items.size();
    out_ << pad_ << key << ":" << (n == 0 ? " []" : "");
    if (doc && *doc) out_ << "  # " << doc;
    out_ << "\n";
    for (size_t i = 0; i < n; ++i) {
      // Each item at indent + 4, its first line's last two pad characters replaced by "- ".
      std::string item = DumpYaml([&](OptionsVisitor& v) { items.visit(i, v); }, static_cast<int>(pad_.size()) + 4);
      if (item.empty()) item = pad_ + "  - {}\n";
      else item.replace(pad_.size() + 2, 2, "- ");
      out_ << item;
    }
  }
  std::string str() const { return out_.str(); }

 private:
  void Line(const char* key, const std::string& value, const char* doc) {
    out_ << pad_ << key << ": " << value;
    if (doc && *doc) out_ << "  # " << doc;
    out_ << "\n";
  }
  std::string pad_;
  std::ostringstream out_;
};

}  // namespace
}  // namespace internal

void ApplyYaml(const YAML::Node& node, const std::string& file, const std::string& prefix, const VisitFn& visit,
               const std::vector<std::string>& other_keys, YamlLines* lines) {
  if (node && !node.IsNull() && !node.IsMap()) {
    throw InputError(YamlWhere(file, node), prefix, internal::Scalar(node), "expected a mapping");
  }
  // A missing key arrives as an undefined ("zombie") node: treat it as an empty mapping.
  const YAML::Node defined = node ? node : YAML::Node();
  internal::YamlApplier applier(defined, file, prefix, other_keys, lines);
  visit(applier);
  applier.CheckUnknown();
}

std::string DumpYaml(const VisitFn& visit, int indent) {
  internal::YamlDumper dumper(indent);
  visit(dumper);
  return dumper.str();
}

namespace {

// Walks every mapping of a document (CheckYamlDocument).
class DocumentChecker {
 public:
  explicit DocumentChecker(const std::string& source) : source_(source) {}
  void Walk(const YAML::Node& node, const std::string& path) {
    if (++nodes_ > kMaxYamlNodes) {
      throw InputError(YamlWhere(source_, node), path, "",
                       "more than " + std::to_string(kMaxYamlNodes) + " YAML nodes (aliases counted at each use)");
    }
    if (node.IsSequence()) {
      size_t i = 0;
      for (const YAML::Node& item : node) Walk(item, path + "[" + std::to_string(i++) + "]");
    } else if (node.IsMap()) {
      std::set<std::string> seen;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar() && !kv.first.IsNull()) {
          throw InputError(YamlWhere(source_, kv.first), path, internal::Scalar(kv.first),
                           "a key must be a plain value, not a list or a mapping");
        }
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("~");
        const std::string dotted = internal::Joined(path, key);
        if (!seen.insert(key).second) throw InputError(YamlWhere(source_, kv.first), dotted, "", "duplicate key");
        Walk(kv.second, dotted);
      }
    }
  }

 private:
  const std::string& source_;
  size_t nodes_ = 0;
};

}  // namespace

void CheckYamlDocument(const YAML::Node& root, const std::string& source) {
  DocumentChecker(source).Walk(root, "");
}

YAML::Node ParseYaml(const std::string& text, const std::string& source) {
  try {
    YAML::Node root = YAML::Load(text);
    CheckYamlDocument(root, source);
    return root;
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.line >= 0 ? source + ":" + std::to_string(e.mark.line + 1) : source;
    throw InputError(where, "", "", "malformed YAML: " + e.msg);
  }
}

YAML::Node ReadYamlFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "", "is a directory, not a YAML file");
  std::ifstream probe(path);
  if (!probe) throw InputError(path, "", "", "cannot open YAML file");
  try {
    YAML::Node root = YAML::LoadFile(path);
    CheckYamlDocument(root, path);
    return root;
  } catch (const YAML::BadFile&) {
    throw InputError(path, "", "", "cannot open YAML file");
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.line >= 0 ? path + ":" + std::to_string(e.mark.line + 1) : path;
    throw InputError(where, "", "", "malformed YAML: " + e.msg);
  }
}

YAML::Node ReadYamlMapping(const std::string& path) {
  YAML::Node root = ReadYamlFile(path);
  if (!root || root.IsNull()) return YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    throw InputError(YamlWhere(path, root), "", internal::Scalar(root), "expected a mapping, not a scalar or a list");
  }
  return root;
}

std::string YamlWhere(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line < 0 ? file : file + ":" + std::to_string(mark.line + 1);
}

void CheckYamlKeys(const YAML::Node& node, const std::string& file, const std::string& prefix,
                   const std::vector<std::string>& allowed) {
  if (!node || node.IsNull()) return;
  if (!node.IsMap()) throw InputError(YamlWhere(file, node), prefix, "", "expected a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : internal::Scalar(kv.first);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string known;
      for (const std::string& a : allowed) known += (known.empty() ? "" : ", ") + a;
      throw InputError(YamlWhere(file, kv.first), internal::Joined(prefix, key), "",
                       "unknown key (known: " + known + ")");
    }
  }
}

void ThrowIfInvalid(const std::string& message, const std::string& file, const std::string& prefix,
                    const YamlLines* lines) {
  if (message.empty()) return;
  // "key = value: problem": the key's line when the load saw it (else the nearest section's).
  std::string where = file;
  const size_t eq = message.find(" = ");
  if (lines && eq != std::string::npos) {
    for (std::string key = internal::Joined(prefix, message.substr(0, eq)); !key.empty();) {
      const auto it = lines->find(key);
      if (it != lines->end()) {
        where = file + ":" + std::to_string(it->second);
        break;
      }
      const size_t dot = key.find_last_of(".[");
      key = dot == std::string::npos ? "" : key.substr(0, dot);
    }
  }
  throw InputError(where, prefix, "", message);
}

void LoadValidated(const YAML::Node& node, const std::string& file, const std::string& prefix, const VisitFn& visit,
                   const std::function<std::string()>& validate, const std::vector<std::string>& other_keys) {
  YamlLines lines;
  ApplyYaml(node, file, prefix, visit, other_keys, &lines);
  ThrowIfInvalid(validate(), file, prefix, &lines);
}

void RequireKeys(const YamlLines& lines, const std::string& file, const std::string& prefix,
                 const std::vector<std::string>& keys) {
  for (const std::string& key : keys) {
    const std::string dotted = internal::Joined(prefix, key);
    if (lines.count(dotted)) continue;
    const auto parent = lines.find(prefix);
    throw InputError(parent == lines.end() ? file : file + ":" + std::to_string(parent->second), dotted, "", "missing");
  }
}

std::string CheckRange(const std::string& key, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return "";
  std::ostringstream s;
  s << key << " = " << value << ": must be in [" << lo << ", " << hi << "]";
  return s.str();
}

std::string CheckPositive(const std::string& key, double value) {
  if (value > 0) return "";
  std::ostringstream s;
  s << key << " = " << value << ": must be > 0";
  return s.str();
}

std::string CheckMin(const std::string& key, double value, double lo) {
  if (value >= lo) return "";
  std::ostringstream s;
  s << key << " = " << value << ": must be >= " << lo;
  return s.str();
}

std::string ResolveBeside(const std::string& file, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty() || fs::path(path).is_absolute() || !fs::is_regular_file(file, ec)) return path;
  return fs::absolute(fs::path(file).parent_path() / path, ec).lexically_normal().string();
}

std::string CheckFinite(const std::string& key, double value) {
  if (std::isfinite(value)) return "";
  std::ostringstream s;
  s << key << " = " << value << ": must be a finite number";
  return s.str();
}

std::string FirstError(std::initializer_list<std::string> messages) {
  for (const std::string& m : messages) {
    if (!m.empty()) return m;
  }
  return "";
}

std::string Prefixed(const std::string& section, const std::string& message) {
  return message.empty() ? message : section + "." + message;
}

void MergeYaml(YAML::Node base, const YAML::Node& overlay) {
  for (const auto& kv : overlay) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsMap() && base[key] && base[key].IsMap()) {
      MergeYaml(base[key], kv.second);
    } else {
      base[key] = kv.second;
    }
  }
}

}  // namespace common
