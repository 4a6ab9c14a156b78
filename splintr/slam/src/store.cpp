#include "splintr/slam/store.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "common/errors.h"
#include "splintr/page_cache.h"

namespace splintr::slam {
namespace internal {

// A prepared statement, finalised at scope exit.
class Stmt {
 public:
  Stmt(sqlite3* db, const char* sql, const std::string& path) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) != SQLITE_OK) {
      throw common::InputError(path, "", "", std::string("map store: ") + sqlite3_errmsg(db));
    }
  }
  ~Stmt() { sqlite3_finalize(s_); }
  Stmt& Int(int i, int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  Stmt& Text(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Stmt& Blob(int i, const std::string& v) {
    sqlite3_bind_blob(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  // Steps once; true while a row is available.
  bool Row(const std::string& path) {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw common::InputError(path, "", "", std::string("map store: ") + sqlite3_errmsg(db_));
  }
  void Run(const std::string& path) {
    Row(path);
    Reset();
  }
  // Ready to bind and step again.
  void Reset() {
    sqlite3_reset(s_);
    sqlite3_clear_bindings(s_);
  }
  int64_t ColInt(int c) const { return sqlite3_column_int64(s_, c); }
  bool ColNull(int c) const { return sqlite3_column_type(s_, c) == SQLITE_NULL; }
  std::string ColText(int c) const {
    const unsigned char* t = sqlite3_column_text(s_, c);
    return t ? std::string(reinterpret_cast<const char*>(t), sqlite3_column_bytes(s_, c)) : std::string();
  }
  std::string ColBlob(int c) const {
    const void* b = sqlite3_column_blob(s_, c);
    return b ? std::string(static_cast<const char*>(b), sqlite3_column_bytes(s_, c)) : std::string();
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

// Whether the database holds a table `name` (tables added after version 1 are made on first use).
bool TableExists(sqlite3* db, const char* name, const std::string& path) {
  Stmt t(db, "SELECT count(*) FROM sqlite_master WHERE type='table' AND name=?", path);
  t.Text(1, name);
  t.Row(path);
  return t.ColInt(0) > 0;
}

}  // namespace internal

namespace {
using internal::Stmt;
using internal::TableExists;

constexpr const char* kFormat = "splintr-map";

// A stored step: an input index in [0, 2^31 - 1).
bool ValidStep(int64_t step) { return step >= 0 && step < INT32_MAX; }

}  // namespace

// ---- Options ----------------------------------------------------------------------------------
void MapStoreOptions::Visit(common::OptionsVisitor& v) {
  v.Field("descriptors_on_disk", &descriptors_on_disk,
          "issue 15: keypoints and descriptors stay in map.db and the page cache; the rest of each fingerprint "
          "resident (off: every fingerprint decoded and held; results the same)");
  v.Field("descriptor_cache_mb", &descriptor_cache_mb,
          "page cache budget with descriptors on disk, MB, [0, 1048576] (ours: ~1,800 two-view nodes)");
}

std::string MapStoreOptions::Validate() const {
  return common::CheckRange("descriptor_cache_mb", descriptor_cache_mb, 0, 1048576);
}

// ---- Paged ridge data -------------------------------------------------------------------------
// The store's reader for paged ridge data: its own read-only connection (WAL: it sees every
// committed step), opened on first use and shared by the sources it hands out, alive as long as
// any of them (it may outlive the store; the configuration must not).
class PageReader {
 public:
  PageReader(std::string path, const Config& config) : path_(std::move(path)), config_(config) {}
  ~PageReader() {
    if (db_) sqlite3_close(db_);
  }
  PageReader(const PageReader&) = delete;
  PageReader& operator=(const PageReader&) = delete;
  std::string Where(int node, int step) const {
    return path_ + " (node " + std::to_string(node) + " step " + std::to_string(step) + ")";
  }
  std::shared_ptr<const RidgeData> Load(int node, int step, const std::string& ridge) const {
    const std::string where = "node " + std::to_string(node) + " step " + std::to_string(step);
    std::string blob;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!db_) {
        if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
          const std::string msg = db_ ? sqlite3_errmsg(db_) : "cannot open";
          sqlite3_close(db_);
          db_ = nullptr;
          throw common::InputError(path_, "", "", "cannot open map for paged data: " + msg);
        }
        sqlite3_busy_timeout(db_, 5000);
      }
      Stmt f(db_, "SELECT data FROM fingerprints WHERE node_id = ? AND step = ?", path_);
      f.Int(1, node).Int(2, step);
      if (f.Row(path_)) {
        blob = f.ColBlob(0);
      } else {
        // Dropped from its node's fingerprint set since (the store keeps it for the paged data).
        bool found = false;
        if (internal::TableExists(db_, "retired", path_)) {
          Stmt r(db_, "SELECT data FROM retired WHERE node_id = ? AND step = ?", path_);
          r.Int(1, node).Int(2, step);
          if ((found = r.Row(path_))) blob = r.ColBlob(0);
        }
        if (!found) throw common::InputError(path_, "fingerprints", where, "a paged fingerprint is missing");
      }
    }
    const Fingerprint fp = DecodeFingerprint(config_, blob, path_ + " (" + where + ")");
    for (const auto& [name, data] : fp.ridges) {
      if (name == ridge) return data;
    }
    throw common::InputError(path_, "fingerprints", where, "the stored fingerprint has no ridge " + ridge);
  }

 private:
  std::string path_;
  const Config& config_;
  mutable std::mutex mutex_;
  mutable sqlite3* db_ = nullptr;
};

namespace {
// One paged ridge's data: the fingerprint of (node, step) in the map, that ridge of it.
class StoredRidge : public RidgeSource {
 public:
  StoredRidge(std::shared_ptr<const PageReader> reader, int node, int step, std::string ridge)
      : reader_(std::move(reader)), node_(node), step_(step), ridge_(std::move(ridge)) {}
  std::shared_ptr<const RidgeData> Load() const override { return reader_->Load(node_, step_, ridge_); }
  std::string Name() const override { return reader_->Where(node_, step_); }

 private:
  std::shared_ptr<const PageReader> reader_;
  int node_, step_;
  std::string ridge_;
};

// A fingerprint's summary: the fingerprint without its pageable ridges (empty when it holds
// none but those), and JSON {"views": [widths], "paged": {ridge: feature count}}.
std::pair<std::string, std::string> Summary(const Config& config, const Fingerprint& fp) {
  Fingerprint small;
  small.views = fp.views;
  nlohmann::json j;
  j["views"] = fp.views.widths;
  j["paged"] = nlohmann::json::object();
  for (const auto& [name, data] : fp.ridges) {
    const Ridge* ridge = config.FindRidge(name);
    if (ridge && ridge->Pageable()) {
      j["paged"][name] = data->FeatureCount();
    } else {
      small.ridges.emplace_back(name, data);
    }
  }
  return {j.dump(), small.ridges.empty() ? std::string() : EncodeFingerprint(small)};
}
}  // namespace

void MapStore::Fail(const std::string& what) const { throw common::InputError(path_, "", "", what); }

void MapStore::Exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    if (msg.find("not a database") != std::string::npos) Fail("not a SPLINTR map (not an SQLite database)");
    Fail("map store: " + msg);
  }
}

MapStore::MapStore(const std::string& path, Mode mode, const Config& config, const MapStoreOptions& options)
    : path_(path), mode_(mode), config_(config), options_(options) {
  if (options_.descriptors_on_disk) {
    SetPageCacheBudget(static_cast<size_t>(options_.descriptor_cache_mb) << 20);
    reader_ = std::make_shared<const PageReader>(path_, config_);
  }
  // Open, refusing to create a read-only map.
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  if (mode == Mode::kReadOnly && !exists) Fail("no such map");
  const int flags = mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "cannot open";
    sqlite3_close(db_);
    db_ = nullptr;
    Fail("cannot open map: " + msg);
  }
  sqlite3_busy_timeout(db_, 5000);
  // A constructor that throws runs no destructor: the connection is closed here.
  try {
    Setup(exists);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

void MapStore::Setup(bool exists) {
  const std::string& path = path_;
  const Mode mode = mode_;
  std::error_code ec;
  // An existing file must already be a SPLINTR map of a version we read.
  bool fresh = !exists;
  if (exists) {
    Exec("SELECT count(*) FROM sqlite_master");  // "file is not a database" surfaces here
    if (!TableExists(db_, "meta", path_)) {
      Stmt any(db_, "SELECT count(*) FROM sqlite_master", path_);
      any.Row(path_);
      if (any.ColInt(0) != 0 || std::filesystem::file_size(path, ec) > 0) Fail("not a SPLINTR map (no meta table)");
      fresh = true;
    }
  }
  if (fresh) {
    if (mode == Mode::kReadOnly) Fail("not a SPLINTR map (empty file)");
    Exec("PRAGMA journal_mode=WAL");
    Exec(
        "BEGIN;"
        "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
        "CREATE TABLE nodes(id INTEGER PRIMARY KEY, created_step INTEGER NOT NULL, thumbnail TEXT NOT NULL);"
        "CREATE TABLE fingerprints(node_id INTEGER NOT NULL, idx INTEGER NOT NULL, step INTEGER NOT NULL,"
        "  data BLOB NOT NULL, PRIMARY KEY(node_id, idx));"
        "CREATE TABLE absorbed(node_id INTEGER NOT NULL, step INTEGER NOT NULL);"
        "CREATE TABLE edges(id INTEGER PRIMARY KEY, src INTEGER NOT NULL, dst INTEGER NOT NULL,"
        "  kind INTEGER NOT NULL, step INTEGER NOT NULL);"
        "CREATE TABLE state(id INTEGER PRIMARY KEY CHECK(id = 0), json TEXT NOT NULL);"
        "CREATE TABLE pending(idx INTEGER PRIMARY KEY, step INTEGER NOT NULL, thumbnail TEXT NOT NULL, data BLOB NOT NULL);"
        "CREATE TABLE events(step INTEGER PRIMARY KEY, json TEXT NOT NULL);"
        "CREATE TABLE attachments(step INTEGER NOT NULL, key TEXT NOT NULL, data BLOB NOT NULL,"
        "  PRIMARY KEY(step, key));"
        "COMMIT;");
    SetMeta("format", kFormat);
    SetMeta("version", std::to_string(kMapStoreVersion));
  } else {
    const std::optional<std::string> format = Meta("format");
    if (!format || *format != kFormat) Fail("not a SPLINTR map (format is '" + format.value_or("") + "')");
    const std::string version = Meta("version").value_or("0");
    int v = 0;
    try {
      v = std::stoi(version);
    } catch (const std::exception&) {
      v = -1;
    }
    if (v < 1 || v > kMapStoreVersion) {
      throw common::InputError(path_, "version", version,
                       "unsupported map version (this build reads 1.." + std::to_string(kMapStoreVersion) + ")");
    }
    if (mode == Mode::kReadWrite) Exec("PRAGMA journal_mode=WAL");
  }
  if (mode == Mode::kReadWrite) Exec("PRAGMA synchronous=FULL");
}

MapStore::~MapStore() {
  if (db_) sqlite3_close(db_);
}

void MapStore::SetMeta(const std::string& key, const std::string& value) {
  if (mode_ == Mode::kReadOnly) Fail("map is open read-only");
  Stmt(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)", path_).Text(1, key).Text(2, value).Run(path_);
}

std::optional<std::string> MapStore::Meta(const std::string& key) {
  Stmt s(db_, "SELECT value FROM meta WHERE key = ?", path_);
  s.Text(1, key);
  if (!s.Row(path_)) return std::nullopt;
  return s.ColText(0);
}

SlamState MapStore::Load() {
  // One read transaction: every table from the same snapshot, even while a writer commits.
  Exec("BEGIN");
  try {
    SlamState state = LoadSnapshot();
    Exec("COMMIT");
    return state;
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

SlamState MapStore::LoadSnapshot() {
  SlamState state;
  // Nodes with their fingerprints (the first creates the node, the rest form its set).
  const bool summaries = reader_ && TableExists(db_, "summaries", path_);
  {
    Stmt n(db_, "SELECT id, created_step, thumbnail FROM nodes ORDER BY id", path_);
    // Prepared once for every node (a map of 10^5 nodes opens in seconds).
    Stmt f(db_, "SELECT step, data FROM fingerprints WHERE node_id = ? ORDER BY idx", path_);
    std::optional<Stmt> summary_query;
    if (summaries) {
      // Only the fingerprints' steps: their data (the last column) is not read.
      summary_query.emplace(db_,
                            "SELECT f.step, s.counts, s.data FROM fingerprints f LEFT JOIN summaries s"
                            " ON s.node_id = f.node_id AND s.step = f.step WHERE f.node_id = ? ORDER BY f.idx",
                            path_);
    }
    while (n.Row(path_)) {
      if (n.ColInt(0) != state.map.size()) Fail("corrupt map: node ids are not dense");
      const int id = static_cast<int>(n.ColInt(0));
      // (step, fingerprint) of the node: from the summaries with descriptors on disk (their
      // pageable ridges paged), else decoded whole (and spilled with descriptors on disk).
      std::vector<std::pair<int, Fingerprint>> fps;
      if (!summaries || !LoadSummaries(*summary_query, id, &fps)) {
        fps.clear();
        f.Reset();
        f.Int(1, id);
        while (f.Row(path_)) {
          if (!ValidStep(f.ColInt(0)))
            Fail("corrupt map: node " + std::to_string(id) + " has a fingerprint of step " +
                 std::to_string(f.ColInt(0)));
          fps.emplace_back(static_cast<int>(f.ColInt(0)),
                           DecodeFingerprint(config_, f.ColBlob(1), path_ + " (node " + std::to_string(id) + ")"));
          if (reader_) Spill(id, fps.back().second, fps.back().first);
        }
      }
      if (fps.empty()) Fail("corrupt map: node " + std::to_string(id) + " has no fingerprint");
      for (size_t k = 0; k < fps.size(); ++k) {
        if (k == 0) {
          state.map.AddNode(std::move(fps[k].second), fps[k].first, n.ColText(2));
        } else {
          state.map.AddToSet(id, std::move(fps[k].second), fps[k].first, 0);
        }
      }
    }
  }
  {
    Stmt a(db_, "SELECT node_id, step FROM absorbed ORDER BY rowid", path_);
    while (a.Row(path_)) {
      if (a.ColInt(0) < 0 || a.ColInt(0) >= state.map.size()) Fail("corrupt map: absorbed step of a missing node");
      if (!ValidStep(a.ColInt(1))) Fail("corrupt map: absorbed step " + std::to_string(a.ColInt(1)));
      state.map.MarkAbsorbed(static_cast<int>(a.ColInt(0)), static_cast<int>(a.ColInt(1)));
    }
    Stmt e(db_, "SELECT src, dst, kind, step FROM edges ORDER BY id", path_);
    while (e.Row(path_)) {
      const int64_t src = e.ColInt(0), dst = e.ColInt(1), kind = e.ColInt(2);
      if (src < 0 || dst < 0 || src >= state.map.size() || dst >= state.map.size() || kind < 0 || kind > 2 ||
          !ValidStep(e.ColInt(3))) {
        Fail("corrupt map: bad edge");
      }
      state.map.AddEdge(static_cast<int>(src), static_cast<int>(dst), static_cast<EdgeKind>(kind),
                        static_cast<int>(e.ColInt(3)));
    }
  }
  // The belief and its accumulated SLL inputs.
  {
    Stmt s(db_, "SELECT json FROM state WHERE id = 0", path_);
    if (s.Row(path_)) {
      nlohmann::json j = nlohmann::json::parse(s.ColText(0), nullptr, false);
      if (j.is_discarded()) Fail("corrupt map: state is not JSON");
      state.belief = BeliefFromJson(j, path_);
    }
    Stmt p(db_, "SELECT step, thumbnail, data FROM pending ORDER BY idx", path_);
    while (p.Row(path_)) {
      if (!ValidStep(p.ColInt(0))) Fail("corrupt map: pending input of step " + std::to_string(p.ColInt(0)));
      state.belief.accumulated.push_back(
          {static_cast<int>(p.ColInt(0)), DecodeFingerprint(config_, p.ColBlob(2), path_ + " (pending input)"), p.ColText(1)});
    }
  }
  CheckState(state);
  // Remember what is on disk.
  nodes_persisted_ = state.map.size();
  edges_persisted_ = static_cast<int>(state.map.edges().size());
  fingerprint_steps_persisted_.clear();
  absorbed_persisted_.clear();
  for (const MapNode& n : state.map.nodes()) {
    fingerprint_steps_persisted_.push_back(n.fingerprint_steps);
    absorbed_persisted_.push_back(n.absorbed_steps.size());
  }
  return state;
}

bool MapStore::LoadSummaries(internal::Stmt& f, int id, std::vector<std::pair<int, Fingerprint>>* out) {
  f.Reset();
  f.Int(1, id);
  const std::string where = path_ + " (node " + std::to_string(id) + " summary)";
  while (f.Row(path_)) {
    if (!ValidStep(f.ColInt(0)))
      Fail("corrupt map: node " + std::to_string(id) + " has a fingerprint of step " + std::to_string(f.ColInt(0)));
    if (f.ColNull(1)) return false;  // written before summaries
    const int step = static_cast<int>(f.ColInt(0));
    const nlohmann::json j = nlohmann::json::parse(f.ColText(1), nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("views") || !j["views"].is_array() || !j.contains("paged") ||
        !j["paged"].is_object()) {
      throw common::InputError(where, "counts", f.ColText(1), "corrupt summary (not the expected JSON)");
    }
    const std::string blob = f.ColBlob(2);
    Fingerprint small = blob.empty() ? Fingerprint{} : DecodeFingerprint(config_, blob, where);
    ViewLayout views;
    for (const nlohmann::json& w : j["views"]) {
      if (!w.is_number_integer() || w.get<int64_t>() <= 0 || w.get<int64_t>() > (1 << 20)) {
        throw common::InputError(where, "views", w.dump(), "view width out of range");
      }
      views.widths.push_back(w.get<int>());
    }
    if (!blob.empty() && views.widths != small.views.widths) {
      throw common::InputError(where, "views", j["views"].dump(), "differ from the summary's fingerprint");
    }
    // The fingerprint in the configuration's ridge order, paged ridges from their sources.
    Fingerprint fp;
    fp.views = views;
    for (const RidgeSlot& slot : config_.ridges) {
      if (j["paged"].contains(slot.name)) {
        const nlohmann::json& c = j["paged"][slot.name];
        if (!c.is_number_integer() || c.get<int64_t>() < 0 || c.get<int64_t>() > INT32_MAX) {
          throw common::InputError(where, "paged." + slot.name, c.dump(), "feature count out of range");
        }
        if (!slot.ridge) continue;  // configured but disabled
        std::shared_ptr<const RidgeData> data =
            slot.ridge->Paged(c.get<int>(), std::make_shared<const StoredRidge>(reader_, id, step, slot.name));
        if (!data) throw common::InputError(where, "paged", slot.name, "this ridge does not page");
        fp.ridges.emplace_back(slot.name, std::move(data));
      } else if (const auto it = std::find_if(small.ridges.begin(), small.ridges.end(),
                                              [&](const auto& p) { return p.first == slot.name; });
                 it != small.ridges.end()) {
        fp.ridges.push_back(*it);
      }
    }
    // As the stored form: a fingerprint holds at least one ridge.
    if (blob.empty() && j["paged"].empty()) {
      throw common::InputError(where, "counts", f.ColText(1), "a fingerprint holds at least one ridge");
    }
    for (const auto& item : j["paged"].items()) {
      if (std::none_of(config_.ridges.begin(), config_.ridges.end(),
                       [&](const RidgeSlot& r) { return r.name == item.key(); })) {
        throw common::InputError(where, "paged", item.key(), "unknown ridge in summary");
      }
    }
    out->emplace_back(step, std::move(fp));
  }
  return true;
}

void MapStore::Spill(int id, const Fingerprint& fp, int step) const {
  for (const auto& [name, data] : fp.ridges) {
    const Ridge* ridge = config_.FindRidge(name);
    if (ridge && ridge->Pageable()) data->Spill(std::make_shared<const StoredRidge>(reader_, id, step, name));
  }
}

void MapStore::CheckState(const SlamState& state) {
  // Every node id the belief names must be in the map (the engine indexes the map with them).
  const int n = state.map.size();
  const Belief& b = state.belief;
  auto node = [&](const char* field, int id, bool none_ok) {
    if ((none_ok && id == -1) || (id >= 0 && id < n)) return;
    throw common::InputError(path_, std::string("state.") + field, std::to_string(id),
                             "names a node the map does not have (it has " + std::to_string(n) + ")");
  };
  node("current", b.current, true);
  node("previous", b.previous, true);
  node("most_likely", b.most_likely, true);
  node("sll_anchor", b.sll_anchor, true);
  for (int id : b.look_ahead) node("look_ahead", id, false);
  for (const SllCandidate& c : b.candidates) {
    node("candidates.candidate", c.candidate, false);
    for (int id : c.heads) node("candidates.heads", id, false);
    for (const std::vector<int>& heads : c.line) {
      for (int id : heads) node("candidates.line", id, false);
    }
  }
  if (b.inputs < 0) throw common::InputError(path_, "state.inputs", std::to_string(b.inputs), "must be >= 0");
  if (!std::isfinite(b.keypoint_sum) || b.keypoint_sum < 0) {
    throw common::InputError(path_, "state.keypoint_sum", std::to_string(b.keypoint_sum), "must be finite and >= 0");
  }
  // Steps: the belief's is the last committed event's; nothing stored is of a later step.
  Stmt ev(db_, "SELECT count(*), min(step), max(step) FROM events", path_);
  ev.Row(path_);
  const int64_t events = ev.ColInt(0);
  const int64_t last = events ? ev.ColInt(2) : -1;
  if (events && (ev.ColInt(1) < 0 || !ValidStep(last))) {
    Fail("corrupt map: an event of step " + std::to_string(ev.ColInt(1) < 0 ? ev.ColInt(1) : last));
  }
  if (b.step < -1 || b.step != last) {
    throw common::InputError(path_, "state.step", std::to_string(b.step),
                             "is not the last stored step (" + std::to_string(last) + ")");
  }
  auto step = [&](const std::string& what, int s) {
    if (s < 0 || s > b.step) {
      throw common::InputError(path_, what, std::to_string(s),
                               "step out of range (the map holds steps 0.." + std::to_string(b.step) + ")");
    }
  };
  for (const MapNode& m : state.map.nodes()) {
    const std::string id = "node " + std::to_string(m.id);
    step(id + " created_step", m.created_step);
    for (int s : m.fingerprint_steps) step(id + " fingerprint step", s);
    for (int s : m.absorbed_steps) step(id + " absorbed step", s);
  }
  for (const MapEdge& e : state.map.edges()) step("edge step", e.step);
  for (const PendingInput& p : b.accumulated) step("pending input step", p.step);
}

void MapStore::Commit(const SlamState& state, const Event& event, const Attachments& attachments,
                      CandidateIndex* index) {
  if (mode_ == Mode::kReadOnly) Fail("map is open read-only");
  std::vector<int> written;  // nodes whose fingerprints this step wrote
  Exec("BEGIN IMMEDIATE");
  try {
    if (!attachments.empty()) {
      // Maps written before attachments existed gain the table on their first attached step.
      Exec("CREATE TABLE IF NOT EXISTS attachments(step INTEGER NOT NULL, key TEXT NOT NULL, data BLOB NOT NULL,"
           "  PRIMARY KEY(step, key))");
      Stmt att(db_, "INSERT OR REPLACE INTO attachments(step, key, data) VALUES(?, ?, ?)", path_);
      for (const auto& [key, data] : attachments) att.Int(1, event.step).Text(2, key).Blob(3, data).Run(path_);
    }
    const SlamMap& map = state.map;
    // New nodes, and fingerprint sets that changed.
    Stmt node(db_, "INSERT INTO nodes(id, created_step, thumbnail) VALUES(?, ?, ?)", path_);
    Stmt del(db_, "DELETE FROM fingerprints WHERE node_id = ?", path_);
    Stmt fp(db_, "INSERT INTO fingerprints(node_id, idx, step, data) VALUES(?, ?, ?, ?)", path_);
    Stmt abs(db_, "INSERT INTO absorbed(node_id, step) VALUES(?, ?)", path_);
    fingerprint_steps_persisted_.resize(map.size());
    absorbed_persisted_.resize(map.size(), 0);
    std::optional<Stmt> summaries, summaries_del;  // with descriptors on disk, prepared on first use
    for (int id = 0; id < map.size(); ++id) {
      const MapNode& n = map.node(id);
      if (id >= nodes_persisted_) node.Int(1, id).Int(2, n.created_step).Text(3, n.thumbnail).Run(path_);
      if (fingerprint_steps_persisted_[id] != n.fingerprint_steps) {
        if (reader_ && !fingerprint_steps_persisted_[id].empty()) {
          // Fingerprints leaving the node's set may still be paged data elsewhere (the runner's
          // inputs, other profiles' maps): kept in table retired for them.
          Exec(
              "CREATE TABLE IF NOT EXISTS retired(node_id INTEGER NOT NULL, step INTEGER NOT NULL,"
              "  data BLOB NOT NULL, PRIMARY KEY(node_id, step))");
          nlohmann::json kept = n.fingerprint_steps;
          Stmt(db_,
               "INSERT OR IGNORE INTO retired(node_id, step, data) SELECT node_id, step, data FROM fingerprints"
               " WHERE node_id = ? AND step NOT IN (SELECT value FROM json_each(?))",
               path_)
              .Int(1, id)
              .Text(2, kept.dump())
              .Run(path_);
        }
        del.Int(1, id).Run(path_);
        for (size_t k = 0; k < n.fingerprints.size(); ++k) {
          fp.Int(1, id).Int(2, static_cast<int64_t>(k)).Int(3, n.fingerprint_steps[k]).Blob(4, EncodeFingerprint(n.fingerprints[k])).Run(path_);
        }
        if (reader_) {
          if (!summaries) {
            Exec(
                "CREATE TABLE IF NOT EXISTS summaries(node_id INTEGER NOT NULL, step INTEGER NOT NULL,"
                "  counts TEXT NOT NULL, data BLOB NOT NULL, PRIMARY KEY(node_id, step))");
            summaries.emplace(db_, "INSERT INTO summaries(node_id, step, counts, data) VALUES(?, ?, ?, ?)", path_);
            summaries_del.emplace(db_, "DELETE FROM summaries WHERE node_id = ?", path_);
          }
          summaries_del->Int(1, id).Run(path_);
          for (size_t k = 0; k < n.fingerprints.size(); ++k) {
            const auto [counts, data] = Summary(config_, n.fingerprints[k]);
            summaries->Int(1, id).Int(2, n.fingerprint_steps[k]).Text(3, counts).Blob(4, data).Run(path_);
          }
        }
        written.push_back(id);
      }
      for (size_t k = absorbed_persisted_[id]; k < n.absorbed_steps.size(); ++k) abs.Int(1, id).Int(2, n.absorbed_steps[k]).Run(path_);
    }
    // The new nodes' BoW vectors (the candidate index's costly part, rebuilt from them on open).
    // Also the vectors the index rebuilt from fingerprints (a map stored without them, or with
    // another vocabulary's), so the next open reads them instead of computing them again.
    const int indexed = index ? std::min(index->size(), map.size()) : 0;
    std::vector<int> unsaved = index ? index->UnsavedBelow(std::min(nodes_persisted_, indexed)) : std::vector<int>{};
    if (index && (indexed > nodes_persisted_ || !unsaved.empty())) {
      Exec("CREATE TABLE IF NOT EXISTS bow(node_id INTEGER PRIMARY KEY, data BLOB NOT NULL)");
      Stmt bow(db_, "INSERT OR REPLACE INTO bow(node_id, data) VALUES(?, ?)", path_);
      for (int id = nodes_persisted_; id < indexed; ++id) unsaved.push_back(id);
      for (int id : unsaved) bow.Int(1, id).Blob(2, index->BowRecord(id)).Run(path_);
    }
    // New edges (append-only).
    Stmt edge(db_, "INSERT INTO edges(id, src, dst, kind, step) VALUES(?, ?, ?, ?, ?)", path_);
    for (size_t i = static_cast<size_t>(edges_persisted_); i < map.edges().size(); ++i) {
      const MapEdge& e = map.edges()[i];
      edge.Int(1, static_cast<int64_t>(i)).Int(2, e.from).Int(3, e.to).Int(4, static_cast<int>(e.kind)).Int(5, e.step).Run(path_);
    }
    // The belief, its pending inputs, and the event.
    nlohmann::json b;
    BeliefToJson(state.belief, &b);
    Stmt(db_, "INSERT OR REPLACE INTO state(id, json) VALUES(0, ?)", path_).Text(1, b.dump()).Run(path_);
    Exec("DELETE FROM pending");
    Stmt pend(db_, "INSERT INTO pending(idx, step, thumbnail, data) VALUES(?, ?, ?, ?)", path_);
    for (size_t k = 0; k < state.belief.accumulated.size(); ++k) {
      const PendingInput& p = state.belief.accumulated[k];
      pend.Int(1, static_cast<int64_t>(k)).Int(2, p.step).Text(3, p.thumbnail).Blob(4, EncodeFingerprint(p.fingerprint)).Run(path_);
    }
    nlohmann::json ej;
    event.ToJson(&ej);
    Stmt(db_, "INSERT OR REPLACE INTO events(step, json) VALUES(?, ?)", path_).Int(1, event.step).Text(2, ej.dump()).Run(path_);
    Exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  // Only after the commit: the new on-disk picture, and the written fingerprints' pageable
  // ridges may leave memory.
  if (reader_) {
    for (int id : written) {
      const MapNode& n = state.map.node(id);
      for (size_t k = 0; k < n.fingerprints.size(); ++k) Spill(id, n.fingerprints[k], n.fingerprint_steps[k]);
    }
  }
  // The index need not keep the BoW vectors now stored (it reads them back from its postings).
  if (index) index->ForgetVectorsBelow(std::min(index->size(), state.map.size()));
  nodes_persisted_ = state.map.size();
  edges_persisted_ = static_cast<int>(state.map.edges().size());
  for (int id = 0; id < state.map.size(); ++id) {
    fingerprint_steps_persisted_[id] = state.map.node(id).fingerprint_steps;
    absorbed_persisted_[id] = state.map.node(id).absorbed_steps.size();
  }
}

std::vector<std::string> MapStore::EventLines() {
  std::vector<std::string> out;
  Stmt s(db_, "SELECT json FROM events ORDER BY step", path_);
  while (s.Row(path_)) out.push_back(s.ColText(0));
  return out;
}

std::vector<std::pair<int, std::string>> MapStore::Attached(const std::string& key) {
  std::vector<std::pair<int, std::string>> out;
  if (!TableExists(db_, "attachments", path_)) return out;
  Stmt s(db_, "SELECT step, data FROM attachments WHERE key = ? ORDER BY step", path_);
  s.Text(1, key);
  while (s.Row(path_)) out.emplace_back(static_cast<int>(s.ColInt(0)), s.ColBlob(1));
  return out;
}

std::map<int, std::string> MapStore::BowRecords() {
  std::map<int, std::string> out;
  if (!TableExists(db_, "bow", path_)) return out;
  Stmt s(db_, "SELECT node_id, data FROM bow ORDER BY node_id", path_);
  while (s.Row(path_)) out.emplace(static_cast<int>(s.ColInt(0)), s.ColBlob(1));
  return out;
}

int MapStore::StepCount() {
  Stmt s(db_, "SELECT count(*) FROM events", path_);
  s.Row(path_);
  return static_cast<int>(s.ColInt(0));
}

}  // namespace splintr::slam
