// Hostile map stores (issue 14): a saved belief or look-ahead set naming a node the map does
// not have, negative or huge steps. Each is one common::InputError naming the map, the field
// and the value when the store opens, never a crash in the engine afterwards.
#include <sqlite3.h>

#include <filesystem>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "../../support/temp_dir.h"
#include "common/errors.h"
#include "common/file.h"
#include "scripted.h"
#include "splintr/scene.h"
#include "splintr/slam/store.h"
#include "splintr/synthetic.h"

namespace splintr::slam {
namespace {

// A 10-node map (nothing matches: each step a new node), closed.
std::string TenNodeMap(const ::splintr::testing::TempDir& dir, const Config& config) {
  const std::string path = dir / "map.db";
  MapStore store(path, MapStore::Mode::kReadWrite, config);
  SlamState st;
  const testing::Scripted s;
  for (int i = 0; i < 10; ++i) {
    Scene scene;
    scene.views.push_back({synthetic::Place({160, 120}, 900 + i), cv::Mat()});
    store.Commit(st, Step(SlamOptions{}, s, &st, config.Extract(scene)));
  }
  REQUIRE(st.map.size() == 10);
  return path;
}

void Sql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  char* err = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  sqlite3_free(err);
  sqlite3_close(db);
  REQUIRE(rc == SQLITE_OK);
}

// The stored belief JSON, edited by `edit`.
void EditState(const std::string& path, const std::function<void(nlohmann::json&)>& edit) {
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "SELECT json FROM state WHERE id = 0", -1, &s, nullptr);
  REQUIRE(sqlite3_step(s) == SQLITE_ROW);
  nlohmann::json j = nlohmann::json::parse(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
  sqlite3_finalize(s);
  sqlite3_close(db);
  edit(j);
  std::string text = j.dump();
  std::string quoted;
  for (char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  Sql(path, "UPDATE state SET json = '" + quoted + "' WHERE id = 0");
}

std::string LoadError(const std::string& path, const Config& config) {
  try {
    MapStore store(path, MapStore::Mode::kReadWrite, config);
    store.Load();
  } catch (const common::InputError& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("A saved belief naming node 9999 of a 10-node map is refused on open") {
  const Config config = Config::Defaults();
  ::splintr::testing::TempDir dir;
  const std::string path = TenNodeMap(dir, config);
  REQUIRE(LoadError(path, config).empty());
  EditState(path, [](nlohmann::json& j) { j["current"] = 9999; });
  CHECK(LoadError(path, config) ==
        path + ": field 'state.current' = '9999': names a node the map does not have (it has 10)");
}

TEST_CASE("A look-ahead set or SLL candidate naming a missing node is refused on open") {
  const Config config = Config::Defaults();
  ::splintr::testing::TempDir dir;
  const std::string path = TenNodeMap(dir, config);
  EditState(path, [](nlohmann::json& j) {
    j["behaviour"] = "ambiguous_path";
    j["look_ahead"] = {2, 3, 10};
  });
  CHECK(LoadError(path, config) == path + ": field 'state.look_ahead' = '10': names a node the map does not have (it has 10)");
  EditState(path, [](nlohmann::json& j) {
    j["look_ahead"] = nlohmann::json::array();
    j["previous"] = -7;
  });
  CHECK(LoadError(path, config) == path + ": field 'state.previous' = '-7': names a node the map does not have (it has 10)");
  EditState(path, [](nlohmann::json& j) {
    j["previous"] = 8;
    j["candidates"] = {{{"candidate", 4}, {"similarity", 0.9}, {"heads", {5}}, {"line", {{4}, {123}}}}};
  });
  CHECK(LoadError(path, config) == path + ": field 'state.candidates.line' = '123': names a node the map does not have (it has 10)");
}

TEST_CASE("A negative or huge step in a map store is refused on open") {
  const Config config = Config::Defaults();
  ::splintr::testing::TempDir dir;
  const std::string path = TenNodeMap(dir, config);
  EditState(path, [](nlohmann::json& j) { j["step"] = 1000000000; });
  CHECK(LoadError(path, config) == path + ": field 'state.step' = '1000000000': is not the last stored step (9)");
  EditState(path, [](nlohmann::json& j) { j["step"] = -5; });
  CHECK(LoadError(path, config) == path + ": field 'state.step' = '-5': is not the last stored step (9)");
  EditState(path, [](nlohmann::json& j) { j["step"] = 9; });
  REQUIRE(LoadError(path, config).empty());
  Sql(path, "UPDATE fingerprints SET step = -3 WHERE node_id = 4");
  CHECK(LoadError(path, config) == path + ": corrupt map: node 4 has a fingerprint of step -3");
  Sql(path, "UPDATE fingerprints SET step = 4000000000 WHERE node_id = 4");
  CHECK(LoadError(path, config) == path + ": corrupt map: node 4 has a fingerprint of step 4000000000");
  Sql(path, "UPDATE fingerprints SET step = 12 WHERE node_id = 4");
  CHECK(LoadError(path, config) ==
        path + ": field 'node 4 created_step' = '12': step out of range (the map holds steps 0..9)");
  Sql(path, "UPDATE fingerprints SET step = 4 WHERE node_id = 4");
  Sql(path, "UPDATE events SET step = -1 WHERE step = 0");
  CHECK(LoadError(path, config) == path + ": corrupt map: an event of step -1");
  Sql(path, "UPDATE events SET step = 0 WHERE step = -1");
  Sql(path, "UPDATE edges SET step = 99 WHERE id = 0");
  CHECK(LoadError(path, config) == path + ": field 'edge step' = '99': step out of range (the map holds steps 0..9)");
}

int OpenFds() {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) n += e.is_symlink() ? 1 : 0;
  return n;
}

// Found by fuzz_map_store (LeakSanitizer): a malformed file made the constructor throw with the
// SQLite connection (and its file descriptor) left open.
TEST_CASE("A malformed map store is refused and its connection closed") {
  const Config config = Config::Defaults();
  ::splintr::testing::TempDir dir;
  const std::string path = dir / "map.db";
  { MapStore fresh(path, MapStore::Mode::kReadWrite, config); }
  std::string bytes = common::ReadFile(path);
  REQUIRE(bytes.size() > 300);
  for (size_t i = 100; i < 300; ++i) bytes[i] = static_cast<char>(0xA5);  // sqlite_master's page header
  common::WriteFileAtomic(path, bytes);
  const int before = OpenFds();
  for (int i = 0; i < 20; ++i) {
    CHECK_THROWS_WITH(MapStore(path, MapStore::Mode::kReadWrite, config),
                      Catch::StartsWith(path + ": ") && (Catch::Contains("malformed") || Catch::Contains("not a SPLINTR map")));
  }
  CHECK(OpenFds() == before);
}

}  // namespace
}  // namespace splintr::slam
