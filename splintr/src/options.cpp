#include "splintr/options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "splintr/errors.h"

namespace splintr {
namespace internal {
namespace {


std::string Joined(const std::string& prefix, const char* key) {
  return prefix.empty() ? std::string(key) : prefix + "." + key;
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
  YamlApplier(const YAML::Node& node, std::string file, std::string prefix, const std::vector<std::string>& other_keys)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)), known_(other_keys.begin(), other_keys.end()) {}

  void Field(const char* key, double* value, const char*) override {
    if (const YAML::Node n = Get(key)) {
      *value = Convert<double>(n, key, "a number");
      if (!std::isfinite(*value)) Fail(n, key, "must be a finite number");
    }
  }
  void Field(const char* key, int* value, const char*) override {
    if (const YAML::Node n = Get(key)) *value = Convert<int>(n, key, "an integer");
  }
  void Field(const char* key, bool* value, const char*) override {
    if (const YAML::Node n = Get(key)) *value = Convert<bool>(n, key, "true or false");
  }
  void Field(const char* key, std::string* value, const char*) override {
    if (const YAML::Node n = Get(key)) *value = Convert<std::string>(n, key, "a string");
  }
  void Field(const char* key, std::vector<std::string>* value, const char*) override {
    if (const YAML::Node n = Get(key)) {
      if (!n.IsSequence()) Fail(n, key, "expected a list of strings");
      value->clear();
      for (const YAML::Node& item : n) value->push_back(Convert<std::string>(item, key, "a string"));
    }
  }
  void Field(const char* key, NamedPaths* value, const char*) override {
    if (const YAML::Node n = Get(key)) {
      if (!n.IsMap()) Fail(n, key, "expected a mapping of name: path");
      value->clear();
      for (const auto& kv : n) {
        value->emplace_back(Convert<std::string>(kv.first, key, "a name"),
                            Resolved(Convert<std::string>(kv.second, key, "a path")));
      }
    }
  }
  void Section(const char* key, const char*, const VisitFn& body) override {
    known_.insert(key);
    YAML::Node child;
    if (node_.IsMap() && node_[key]) child = node_[key];
    ApplyYaml(child, file_, Joined(prefix_, key), body);
  }

  // Rejects keys that no member claimed.
  void CheckUnknown() const {
    if (!node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!known_.count(key)) {
        throw InputError(YamlWhere(file_, kv.first), Joined(prefix_, key.c_str()), "", "unknown key");
      }
    }
  }

 private:
  YAML::Node Get(const char* key) {
    known_.insert(key);
    if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    YAML::Node n = node_[key];
    if (!n) return YAML::Node(YAML::NodeType::Undefined);
    if (n.IsNull()) Fail(n, key, "has no value");
    return n;
  }
  // A relative path read from a YAML file names a file beside it: it becomes absolute,
  // relative to the file's folder (as a scenario's `route`), so the expanded YAML loads from
  // anywhere. Text that is not a file ("<arguments>", "inline") leaves paths as given.
  std::string Resolved(const std::string& path) const {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (path.empty() || fs::path(path).is_absolute() || !fs::is_regular_file(file_, ec)) return path;
    return fs::absolute(fs::path(file_).parent_path() / path, ec).lexically_normal().string();
  }
  template <typename T>
  T Convert(const YAML::Node& n, const char* key, const char* expected) const {
    try {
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
};

std::string FormatDouble(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, res.ptr);
  // Keep a decimal point so the YAML type reads back as a number, not an integer.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// Writes the visited members as commented YAML.
class YamlDumper : public OptionsVisitor {
 public:
  explicit YamlDumper(int indent) : pad_(indent, ' ') {}
  void Field(const char* key, double* v, const char* doc) override { Line(key, FormatDouble(*v), doc); }
  void Field(const char* key, int* v, const char* doc) override { Line(key, std::to_string(*v), doc); }
  void Field(const char* key, bool* v, const char* doc) override { Line(key, *v ? "true" : "false", doc); }
  void Field(const char* key, std::string* v, const char* doc) override { Line(key, Quote(*v), doc); }
  void Field(const char* key, std::vector<std::string>* v, const char* doc) override {
    std::string s = "[";
    for (size_t i = 0; i < v->size(); ++i) s += (i ? ", " : "") + Quote((*v)[i]);
    Line(key, s + "]", doc);
  }
  void Field(const char* key, NamedPaths* v, const char* doc) override {
    std::string s = "{";
    for (size_t i = 0; i < v->size(); ++i) {
      s += (i ? ", " : "") + Quote((*v)[i].first) + ": " + Quote((*v)[i].second);
    }
    Line(key, s + "}", doc);
  }
  void Section(const char* key, const char* doc, const VisitFn& body) override {
    out_ << pad_ << key << ":";
    if (doc && *doc) out_ << "  # " << doc;
    out_ << "\n" << DumpYaml(body, static_cast<int>(pad_.size()) + 2);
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

void ApplyYaml(const YAML::Node& node, const std::string& file, const std::string& prefix,
               const VisitFn& visit, const std::vector<std::string>& other_keys) {
  if (node && !node.IsNull() && !node.IsMap()) {
    throw InputError(YamlWhere(file, node), prefix, internal::Scalar(node),
                     "expected a mapping");
  }
  // A missing key arrives as an undefined ("zombie") node: treat it as an empty mapping.
  const YAML::Node defined = node ? node : YAML::Node();
  internal::YamlApplier applier(defined, file, prefix, other_keys);
  visit(applier);
  applier.CheckUnknown();
}

std::string DumpYaml(const VisitFn& visit, int indent) {
  internal::YamlDumper dumper(indent);
  visit(dumper);
  return dumper.str();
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
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string known;
      for (const std::string& a : allowed) known += (known.empty() ? "" : ", ") + a;
      throw InputError(YamlWhere(file, kv.first), prefix.empty() ? key : prefix + "." + key, "",
                       "unknown key (known: " + known + ")");
    }
  }
}

void ThrowIfInvalid(const std::string& message, const std::string& file, const std::string& prefix) {
  if (!message.empty()) throw InputError(file, prefix, "", message);
}

std::string CheckRange(const char* key, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return "";
  std::ostringstream s;
  s << key << " = " << value << ": must be in [" << lo << ", " << hi << "]";
  return s.str();
}

std::string CheckPositive(const char* key, double value) {
  if (value > 0) return "";
  std::ostringstream s;
  s << key << " = " << value << ": must be > 0";
  return s.str();
}

std::string CheckMin(const char* key, int value, int lo) {
  if (value >= lo) return "";
  std::ostringstream s;
  s << key << " = " << value << ": must be >= " << lo;
  return s.str();
}

}  // namespace splintr
