// The topological map (thesis §5.1, §5.2): a directed graph whose nodes wrap fingerprints
// and whose edges are travel edges, loop-closure edges and self-loops. Boost.Graph
// underneath (kept out of this header). Node ids are dense, in creation order.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "splintr/compare_context.h"
#include "splintr/fingerprint.h"

namespace splintr::slam {

enum class EdgeKind { kTravel = 0, kLoopClosure = 1, kSelfLoop = 2 };
const char* EdgeKindName(EdgeKind k);

struct MapEdge {
  int from = 0, to = 0;
  EdgeKind kind = EdgeKind::kTravel;
  int step = 0;  // the input step that added it
};

// A map node. Without fingerprint sets (§6.2.1) `fingerprints` holds the one fingerprint
// the node was created with; with them, each later visit's fingerprint is kept as well.
struct MapNode {
  int id = 0;
  int created_step = 0;                 // the input step that created the node
  std::vector<int> absorbed_steps;      // later input steps that matched and moved here
  std::vector<Fingerprint> fingerprints;
  std::vector<int> fingerprint_steps;   // the input step of each fingerprint
  std::string thumbnail;                // optional image path for HTML views
};

class SlamMap {
 public:
  SlamMap();
  ~SlamMap();
  SlamMap(const SlamMap& other);
  SlamMap& operator=(const SlamMap& other);
  SlamMap(SlamMap&&) noexcept;
  SlamMap& operator=(SlamMap&&) noexcept;

  // Adds a node wrapping `fp`, created at input step `step`; returns its id.
  int AddNode(Fingerprint fp, int step, std::string thumbnail = "");
  void AddEdge(int from, int to, EdgeKind kind, int step);
  // Adds a later visit's fingerprint to a node's set, dropping the oldest beyond `max_size`.
  void AddToSet(int node, Fingerprint fp, int step, int max_size);
  void MarkAbsorbed(int node, int step);

  int size() const { return static_cast<int>(nodes_.size()); }
  bool empty() const { return nodes_.empty(); }
  const MapNode& node(int id) const { return nodes_.at(id); }
  const std::vector<MapNode>& nodes() const { return nodes_; }
  const std::vector<MapEdge>& edges() const { return edges_; }
  // Predecessors and successors of `id` (thesis §5.2.3), sorted, without `id` itself.
  std::vector<int> Neighbours(int id) const;
  // The look-ahead set of §5.2.3: the neighbours and the node itself, sorted.
  std::vector<int> LookAhead(int id) const;
  bool HasEdge(int from, int to) const;
  // Document frequencies of the words read at the nodes (a node is a document; its words are
  // the RidgeData::Terms of all its fingerprints), kept up to date as nodes and sets change.
  const DocumentFrequencies& word_frequencies() const { return words_; }

  // Structural equality plus byte-equal fingerprints.
  bool operator==(const SlamMap& other) const;

 private:
  struct Graph;
  std::vector<MapNode> nodes_;
  std::vector<MapEdge> edges_;
  std::unique_ptr<Graph> graph_;  // Boost.Graph adjacency (bidirectional), mirrors edges_
  // Derived from the nodes' fingerprints (so not part of equality): each node's terms, sorted,
  // and their document frequencies.
  void UpdateWords(int node);
  std::vector<std::vector<std::string>> node_words_;
  DocumentFrequencies words_;
};

}  // namespace splintr::slam
