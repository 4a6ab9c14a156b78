// ATTRIBUTION: the third-party works a built world holds (furniture models, photographs,
// fonts' glyphs, text corpora), each with its author, licence and source, as YAML.
#include <yaml-cpp/yaml.h>

#include "common/file.h"
#include "common/options.h"
#include "internal.h"
#include "sim/world/build.h"

namespace sim {

void WriteAttribution(const World& world, const std::string& path) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "world" << YAML::Value << world.name;
  e << YAML::Key << "works" << YAML::Value << YAML::BeginSeq;
  for (const Attribution& a : world.attributions) {
    e << YAML::BeginMap;
    e << YAML::Key << "kind" << YAML::Value << a.kind;
    e << YAML::Key << "title" << YAML::Value << YAML::DoubleQuoted << a.title;
    e << YAML::Key << "author" << YAML::Value << YAML::DoubleQuoted << a.author;
    e << YAML::Key << "licence" << YAML::Value << YAML::DoubleQuoted << a.licence;
    e << YAML::Key << "source" << YAML::Value << YAML::DoubleQuoted << a.source;
    e << YAML::Key << "used_by" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const std::string& u : a.used_by) e << YAML::DoubleQuoted << u;
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  common::WriteFileAtomic(path,
                          "# Third-party works copied into this world by `splintr-sim build-world`, with their\n"
                          "# authors, licences and sources. The world holds its own copies (textures/, world.bin);\n"
                          "# loading it reads nothing from where they came from.\n" +
                              std::string(e.c_str()) + "\n");
}

namespace internal {

void ReadAttribution(const std::string& path, World* world) {
  const YAML::Node root = common::ReadYamlFile(path);
  common::CheckYamlKeys(root, path, "", {"world", "works"});
  const YAML::Node works = root["works"];
  if (!works || works.IsNull()) return;
  if (!works.IsSequence()) Fail(common::YamlWhere(path, works), "works", "expected a list");
  for (size_t i = 0; i < works.size(); ++i) {
    const std::string f = "works[" + std::to_string(i) + "]";
    const YAML::Node n = works[i];
    common::CheckYamlKeys(n, path, f, {"kind", "title", "author", "licence", "source", "used_by"});
    Attribution a;
    try {
      a.kind = n["kind"].as<std::string>("");
      a.title = n["title"].as<std::string>("");
      a.author = n["author"].as<std::string>("");
      a.licence = n["licence"].as<std::string>("");
      a.source = n["source"].as<std::string>("");
      if (n["used_by"]) a.used_by = n["used_by"].as<std::vector<std::string>>();
    } catch (const YAML::Exception&) {
      Fail(common::YamlWhere(path, n), f, "expected text fields and a used_by list");
    }
    world->attributions.push_back(a);
  }
}

}  // namespace internal
}  // namespace sim
