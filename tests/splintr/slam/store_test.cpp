#include "splintr/slam/store.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "../../support/temp_dir.h"
#include "common/errors.h"
#include "scripted.h"
#include "splintr/keypoint_ridge.h"
#include "splintr/page_cache.h"
#include "splintr/scene.h"
#include "splintr/synthetic.h"

namespace splintr::slam {
namespace {

using testing::Scripted;

// Small real fingerprints, one per step (distinct synthetic places).
std::vector<Fingerprint> Inputs(const Config& config, int n) {
  std::vector<Fingerprint> out;
  for (int i = 0; i < n; ++i) {
    Scene s;
    s.views.push_back({synthetic::Place({160, 120}, 700 + i), cv::Mat()});
    out.push_back(config.Extract(s));
  }
  return out;
}

// Every keypoint ridge of the map's fingerprints: paged (true) or all resident (false).
bool AllPaged(const SlamMap& map, bool paged) {
  for (const MapNode& n : map.nodes()) {
    for (const Fingerprint& fp : n.fingerprints) {
      const auto* k = dynamic_cast<const KeypointRidgeData*>(fp.Find("keypoint"));
      if (!k || k->paged() != paged) return false;
    }
  }
  return true;
}

// A script with a loop closure, an SLL episode and a false alarm.
Scripted Script() {
  Scripted s;
  s.Set(6, 2, 0.9);
  s.Set(9, 1, 0.8);
  s.Set(9, 4, 0.8);
  return s;
}

TEST_CASE("A map store reopens to the same state, step by step") {
  const Config config = Config::Defaults();
  const auto inputs = Inputs(config, 12);
  const Scripted s = Script();
  ::splintr::testing::TempDir dir;
  SlamState live;
  {
    MapStore store(dir / "map.db", MapStore::Mode::kReadWrite, config);
    for (int i = 0; i < 12; ++i) {
      const Event e = Step(SlamOptions{.fingerprint_sets = true}, s, &live, inputs[i], "thumb" + std::to_string(i));
      store.Commit(live, e);
      if (i == 9) {
        // Mid-SLL: the accumulated inputs are persisted too.
        REQUIRE_FALSE(live.belief.accumulated.empty());
        MapStore peek(dir / "map.db", MapStore::Mode::kReadOnly, config);
        CHECK(peek.Load() == live);
      }
    }
    store.SetMeta("config", "compare: {}");
  }
  MapStore again(dir / "map.db", MapStore::Mode::kReadWrite, config);
  SlamState loaded = again.Load();
  CHECK(loaded == live);
  CHECK(again.StepCount() == 12);
  CHECK(again.EventLines().size() == 12);
  CHECK(again.Meta("config") == std::string("compare: {}"));
  // Mapping continues from the reopened state exactly as it would have.
  const Event a = Step(SlamOptions{}, s, &loaded, inputs[0]);
  const Event b = Step(SlamOptions{}, s, &live, inputs[0]);
  again.Commit(loaded, a);
  CHECK(loaded == live);
  CHECK(a.decision == b.decision);
}

TEST_CASE("A child killed mid-run leaves a store with every committed step") {
  const Config config = Config::Defaults();
  const auto inputs = Inputs(config, 40);
  // In memory as before issue 15, and with descriptors on disk (summaries and spills).
  const MapStoreOptions options{.descriptors_on_disk = GENERATE(false, true), .descriptor_cache_mb = 8};
  CAPTURE(options.descriptors_on_disk);
  const Scripted s = Script();
  ::splintr::testing::TempDir dir;
  const std::string path = dir / "map.db";
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // The child maps forever (cycling the inputs) until it is killed.
    try {
      MapStore store(path, MapStore::Mode::kReadWrite, config, options);
      SlamState st;
      for (int i = 0;; ++i) store.Commit(st, Step(SlamOptions{}, s, &st, inputs[i % 40]));
    } catch (...) {
    }
    ::_exit(1);
  }
  // Wait until a few steps are committed, then kill it without warning.
  int committed = 0;
  for (int tries = 0; tries < 600 && committed < 15; ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    try {
      MapStore peek(path, MapStore::Mode::kReadOnly, config);
      committed = peek.StepCount();
    } catch (const common::InputError&) {
      // not created yet
    }
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(committed >= 15);
  // Reopen: every committed step is there and the state equals a replay of those steps.
  MapStore store(path, MapStore::Mode::kReadWrite, config, options);
  const SlamState loaded = store.Load();
  CHECK(AllPaged(loaded.map, options.descriptors_on_disk));
  const int steps = store.StepCount();
  CHECK(steps >= committed);
  CHECK(loaded.belief.step == steps - 1);
  SlamState replay;
  for (int i = 0; i < steps; ++i) Step(SlamOptions{}, s, &replay, inputs[i % 40]);
  CHECK(loaded == replay);
  SetPageCacheBudget(kDefaultPageCacheBytes);
}

std::vector<std::string> EventJson(const std::vector<Event>& events) {
  std::vector<std::string> out;
  for (const Event& e : events) {
    nlohmann::json j;
    e.ToJson(&j);
    out.push_back(j.dump());
  }
  return out;
}

TEST_CASE("Descriptors on disk: the same events and map as in memory, whatever the page cache's size") {
  const Config config = Config::Defaults();
  // Places 0-5 three times (each visit its own fingerprint objects), so loop detection and path
  // following compare nodes, and the third visits push the second out of the sets.
  std::vector<Fingerprint> inputs;
  for (int round = 0; round < 3; ++round) {
    for (const Fingerprint& fp : Inputs(config, 6)) inputs.push_back(fp);
  }
  const FingerprintSimilarity similarity(config);
  // Sets of two: the revisits' fingerprints join their nodes' sets and push older ones out.
  const SlamOptions options{.fingerprint_sets = true, .max_set_size = 2};
  // In memory, no store.
  SlamState memory;
  std::vector<Event> memory_events;
  for (int round = 0; round < 3; ++round) {
    for (const Fingerprint& fp : Inputs(config, 6)) memory_events.push_back(Step(options, similarity, &memory, fp));
  }
  REQUIRE(AllPaged(memory.map, false));

  const int budget_mb = GENERATE(0, 1, 64);
  CAPTURE(budget_mb);
  ::splintr::testing::TempDir dir;
  const MapStoreOptions paged{.descriptors_on_disk = true, .descriptor_cache_mb = budget_mb};
  SlamState live;
  std::vector<Event> live_events;
  const PageCacheStats before = GetPageCacheStats();
  {
    MapStore store(dir / "map.db", MapStore::Mode::kReadWrite, config, paged);
    for (const Fingerprint& fp : inputs) {
      live_events.push_back(Step(options, similarity, &live, fp));
      store.Commit(live, live_events.back());
    }
  }
  CHECK(EventJson(live_events) == EventJson(memory_events));
  CHECK(AllPaged(live.map, true));
  CHECK(live == memory);  // byte-equal fingerprints: the paged ones read back from map.db
  // Every input, in a set or pushed out of one since, still reads back (a pushed-out one from
  // table retired).
  const std::vector<Fingerprint> fresh = Inputs(config, 6);
  for (size_t i = 0; i < inputs.size(); ++i) CHECK(EncodeFingerprint(inputs[i]) == EncodeFingerprint(fresh[i % 6]));
  {
    sqlite3* db = nullptr;
    REQUIRE(sqlite3_open((dir / "map.db").c_str(), &db) == SQLITE_OK);
    sqlite3_stmt* q = nullptr;
    REQUIRE(sqlite3_prepare_v2(db, "SELECT count(*) FROM retired", -1, &q, nullptr) == SQLITE_OK);
    REQUIRE(sqlite3_step(q) == SQLITE_ROW);
    CHECK(sqlite3_column_int(q, 0) >= 1);
    sqlite3_finalize(q);
    sqlite3_close(db);
  }
  const PageCacheStats after = GetPageCacheStats();
  CHECK(after.budget == static_cast<size_t>(budget_mb) << 20);
  CHECK(after.bytes <= after.budget);
  if (budget_mb == 0) CHECK(after.misses > before.misses);  // every use read the disk

  // Reopened with descriptors on disk: only summaries read (nothing decoded whole and spilled
  // into the cache), every keypoint ridge paged, the same map; mapping goes on as in memory.
  SetPageCacheBudget(size_t{64} << 20);
  const PageCacheStats open0 = GetPageCacheStats();
  MapStore peek(dir / "map.db", MapStore::Mode::kReadOnly, config, paged);
  CHECK(AllPaged(peek.Load().map, true));
  CHECK(GetPageCacheStats().bytes == open0.bytes);
  MapStore again(dir / "map.db", MapStore::Mode::kReadWrite, config, paged);
  SlamState loaded = again.Load();
  CHECK(AllPaged(loaded.map, true));
  CHECK(loaded == memory);
  const Event a = Step(options, similarity, &loaded, fresh[2]);
  const Event b = Step(options, similarity, &memory, fresh[2]);
  CHECK(EventJson({a}) == EventJson({b}));
  again.Commit(loaded, a);
  CHECK(loaded == memory);

  // The same file opened without descriptors on disk: decoded whole, as before issue 15.
  MapStore plain(dir / "map.db", MapStore::Mode::kReadOnly, config);
  const SlamState whole = plain.Load();
  CHECK(AllPaged(whole.map, false));
  CHECK(whole == memory);
  SetPageCacheBudget(kDefaultPageCacheBytes);
}

TEST_CASE("A map written in memory opens with descriptors on disk, its fingerprints spilled") {
  const Config config = Config::Defaults();
  const auto inputs = Inputs(config, 5);
  const FingerprintSimilarity similarity(config);
  ::splintr::testing::TempDir dir;
  SlamState live;
  {
    MapStore store(dir / "map.db", MapStore::Mode::kReadWrite, config);
    for (const Fingerprint& fp : inputs) store.Commit(live, Step(SlamOptions{}, similarity, &live, fp));
  }
  MapStore paged(dir / "map.db", MapStore::Mode::kReadWrite, config, MapStoreOptions{.descriptors_on_disk = true});
  SlamState loaded = paged.Load();
  CHECK(AllPaged(loaded.map, true));  // no summaries: decoded whole, then spilled
  CHECK(loaded == live);
  // Its later steps write summaries for what they change; the next open reads both kinds.
  const Event e = Step(SlamOptions{}, similarity, &loaded, Inputs(config, 7)[6]);
  paged.Commit(loaded, e);
  MapStore mixed(dir / "map.db", MapStore::Mode::kReadOnly, config, MapStoreOptions{.descriptors_on_disk = true});
  const SlamState reread = mixed.Load();
  CHECK(AllPaged(reread.map, true));
  CHECK(reread == loaded);
}

TEST_CASE("Descriptors on disk: a corrupt summary or a lost fingerprint is a clear error") {
  const Config config = Config::Defaults();
  const FingerprintSimilarity similarity(config);
  ::splintr::testing::TempDir dir;
  const MapStoreOptions paged{.descriptors_on_disk = true, .descriptor_cache_mb = 0};
  {
    MapStore store(dir / "map.db", MapStore::Mode::kReadWrite, config, paged);
    SlamState st;
    for (const Fingerprint& fp : Inputs(config, 3)) store.Commit(st, Step(SlamOptions{}, similarity, &st, fp));
  }
  sqlite3* db = nullptr;
  const auto exec = [&](const char* sql) {
    REQUIRE(sqlite3_open((dir / "map.db").c_str(), &db) == SQLITE_OK);
    REQUIRE(sqlite3_exec(db, sql, nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(db);
  };
  exec("UPDATE summaries SET counts = json_set(counts, '$.paged.keypoint', -4) WHERE node_id = 1");
  {
    MapStore bad(dir / "map.db", MapStore::Mode::kReadOnly, config, paged);
    CHECK_THROWS_WITH(bad.Load(),
                      Catch::Contains("map.db") && Catch::Contains("paged.keypoint") && Catch::Contains("-4"));
  }
  exec("UPDATE summaries SET counts = 'junk' WHERE node_id = 1");
  {
    MapStore bad(dir / "map.db", MapStore::Mode::kReadOnly, config, paged);
    CHECK_THROWS_WITH(bad.Load(), Catch::Contains("map.db") && Catch::Contains("counts") && Catch::Contains("junk"));
  }
  exec("UPDATE summaries SET counts = '{\"views\": [], \"paged\": {}}', data = X'' WHERE node_id = 1");
  {
    MapStore bad(dir / "map.db", MapStore::Mode::kReadOnly, config, paged);
    CHECK_THROWS_WITH(bad.Load(), Catch::Contains("map.db") && Catch::Contains("at least one ridge"));
  }
  // A summary whose keypoint count is not the stored ridge's: the page miss names node and step.
  exec("DELETE FROM summaries WHERE node_id = 1");
  exec(
      "UPDATE summaries SET counts = json_set(counts, '$.paged.keypoint', json_extract(counts, '$.paged.keypoint') + 1)"
      " WHERE node_id = 0");
  {
    MapStore bad(dir / "map.db", MapStore::Mode::kReadOnly, config, paged);
    SlamState st = bad.Load();
    CHECK_THROWS_WITH(Step(SlamOptions{}, similarity, &st, Inputs(config, 5)[4]),
                      Catch::Contains("map.db (node 0 step 0)") && Catch::Contains("keypoint") &&
                          Catch::Contains("not the one paged out"));
  }
  exec(
      "UPDATE summaries SET counts = json_set(counts, '$.paged.keypoint', json_extract(counts, '$.paged.keypoint') - 1)"
      " WHERE node_id = 0");
  // A fingerprint whose summary is intact but whose data is gone: the page miss names it.
  exec("UPDATE fingerprints SET data = X'00112233' WHERE node_id = 2");
  MapStore lost(dir / "map.db", MapStore::Mode::kReadOnly, config, paged);
  SlamState st = lost.Load();  // node 1 has no summary, node 2 has: it opens
  CHECK_THROWS_WITH(
      Step(SlamOptions{}, similarity, &st, Inputs(config, 5)[4]),
      Catch::Contains("map.db") && Catch::Contains("node 2") && Catch::Contains("not a SPLINTR fingerprint"));
  SetPageCacheBudget(kDefaultPageCacheBytes);
}

TEST_CASE("Not a map, a newer map, a missing map: clear errors") {
  const Config config = Config::Defaults();
  ::splintr::testing::TempDir dir;
  const std::string junk = dir.Write("junk.db", std::string(4096, 'x'));
  CHECK_THROWS_WITH(MapStore(junk, MapStore::Mode::kReadWrite, config),
                    Catch::Contains("junk.db") && Catch::Contains("not a SPLINTR map"));
  CHECK_THROWS_WITH(MapStore(dir / "none.db", MapStore::Mode::kReadOnly, config), Catch::Contains("no such map"));

  // An SQLite database of something else.
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open((dir / "other.db").c_str(), &db) == SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE photos(id INTEGER)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  CHECK_THROWS_WITH(MapStore(dir / "other.db", MapStore::Mode::kReadWrite, config), Catch::Contains("not a SPLINTR map"));

  // A map from a newer version.
  { MapStore m(dir / "new.db", MapStore::Mode::kReadWrite, config); }
  REQUIRE(sqlite3_open((dir / "new.db").c_str(), &db) == SQLITE_OK);
  sqlite3_exec(db, "UPDATE meta SET value = '99' WHERE key = 'version'", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  CHECK_THROWS_WITH(MapStore(dir / "new.db", MapStore::Mode::kReadOnly, config),
                    Catch::Contains("version") && Catch::Contains("99"));

  // A corrupt fingerprint inside a map.
  {
    MapStore m(dir / "bad.db", MapStore::Mode::kReadWrite, config);
    SlamState st;
    Scripted s;
    m.Commit(st, Step(SlamOptions{}, s, &st, Inputs(config, 1)[0]));
  }
  REQUIRE(sqlite3_open((dir / "bad.db").c_str(), &db) == SQLITE_OK);
  sqlite3_exec(db, "UPDATE fingerprints SET data = X'00112233'", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  MapStore bad(dir / "bad.db", MapStore::Mode::kReadOnly, config);
  CHECK_THROWS_WITH(bad.Load(), Catch::Contains("bad.db") && Catch::Contains("not a SPLINTR fingerprint"));
}

}  // namespace
}  // namespace splintr::slam
