// The SQLite map store: nodes, fingerprints (the core's serialised form), edges, engine
// state and events. Each step commits in one transaction (WAL, synchronous=FULL), so a run
// killed at any moment leaves a store that opens with every committed step. A map can be
// reopened to continue mapping, or opened read-only to localize.
// With slam.store.descriptors_on_disk (issue 15) the keypoint ridge's data is paged: written in
// the fingerprint as always, plus a summary of the fingerprint without it (table summaries,
// created on first use); Load reads the summaries only, and every fingerprint committed or
// loaded keeps its keypoints in the page cache (splintr/page_cache.h), read back on a miss.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "splintr/config.h"
#include "splintr/slam/engine.h"
#include "splintr/slam/store_options.h"

struct sqlite3;

namespace splintr::slam {

constexpr int kMapStoreVersion = 1;

class PageReader;  // store.cpp: the paged ridges' reader
namespace internal {
class Stmt;  // store.cpp: a prepared SQLite statement
}

class MapStore {
 public:
  enum class Mode { kReadWrite, kReadOnly };
  // Opens (kReadWrite: or creates) a map. `config` decodes the fingerprints and must outlive
  // the store and, with descriptors on disk, every fingerprint it loaded or committed (a page
  // miss decodes through it). Throws common::InputError naming the path when the file is not a
  // SPLINTR map, is of a newer version, or is corrupt. `options.descriptors_on_disk` sets the
  // process's page cache budget.
  MapStore(const std::string& path, Mode mode, const Config& config, const MapStoreOptions& options = {});
  ~MapStore();
  MapStore(const MapStore&) = delete;
  MapStore& operator=(const MapStore&) = delete;

  // The stored map and belief (empty for a new map). Throws common::InputError naming the path
  // when the belief names a node the map lacks, or a stored step is negative or later than the
  // belief's (the last committed event's).
  SlamState Load();
  // Per-step data of the caller (e.g. the testbed's input fingerprint and ground truth),
  // committed in the same transaction as the step: key -> bytes.
  using Attachments = std::vector<std::pair<std::string, std::string>>;
  // Persists everything the step changed, with its event and attachments, in one transaction.
  // With `index` (the map's candidate index, not owned), the new nodes' BoW vectors too (table
  // bow, created on first use: maps written before it load as before); after the commit the
  // index forgets the vectors it stored (CandidateIndex::ForgetVectorsBelow).
  void Commit(const SlamState& state, const Event& event, const Attachments& attachments = {},
              CandidateIndex* index = nullptr);
  // The stored BoW vectors (CandidateIndex::BowRecord) by node id; empty when there are none.
  std::map<int, std::string> BowRecords();
  // Every step's attachment under `key`, in step order: (step, bytes).
  std::vector<std::pair<int, std::string>> Attached(const std::string& key);
  // Stored events as JSON lines, in step order.
  std::vector<std::string> EventLines();
  int StepCount();  // events stored

  // Free-form metadata (e.g. the expanded configuration); kept across reopen.
  void SetMeta(const std::string& key, const std::string& value);
  std::optional<std::string> Meta(const std::string& key);
  const std::string& path() const { return path_; }

 private:
  void Exec(const char* sql);
  void Setup(bool exists);  // the constructor's checks of an opened file
  SlamState LoadSnapshot();
  void CheckState(const SlamState& state);
  [[noreturn]] void Fail(const std::string& what) const;
  std::string path_;
  Mode mode_;
  const Config& config_;
  sqlite3* db_ = nullptr;
  // What is already on disk, to write only what a step changed.
  int nodes_persisted_ = 0, edges_persisted_ = 0;
  std::vector<std::vector<int>> fingerprint_steps_persisted_;
  std::vector<size_t> absorbed_persisted_;
  MapStoreOptions options_;
  std::shared_ptr<const PageReader> reader_;  // with descriptors on disk
  // Fingerprints of node `id` from the summary table (`query`, store.cpp's); false when a
  // fingerprint has none.
  bool LoadSummaries(internal::Stmt& query, int id, std::vector<std::pair<int, Fingerprint>>* out);
  void Spill(int id, const Fingerprint& fp, int step) const;
};

}  // namespace splintr::slam
