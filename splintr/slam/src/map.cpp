#include "splintr/slam/map.h"

#include <algorithm>
#include <set>

#include <boost/graph/adjacency_list.hpp>

namespace splintr::slam {

const char* EdgeKindName(EdgeKind k) {
  switch (k) {
    case EdgeKind::kTravel: return "travel";
    case EdgeKind::kLoopClosure: return "loop_closure";
    case EdgeKind::kSelfLoop: return "self_loop";
  }
  return "?";
}

// The graph proper: vertices are node ids, edges carry their index into edges_.
struct SlamMap::Graph {
  using Adjacency = boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, boost::no_property,
                                          boost::property<boost::edge_index_t, int>>;
  Adjacency g;
};

SlamMap::SlamMap() : graph_(std::make_unique<Graph>()) {}
SlamMap::~SlamMap() = default;
SlamMap::SlamMap(const SlamMap& o)
    : nodes_(o.nodes_), edges_(o.edges_), graph_(std::make_unique<Graph>(*o.graph_)), node_words_(o.node_words_), words_(o.words_) {}
SlamMap& SlamMap::operator=(const SlamMap& o) {
  if (this != &o) {
    nodes_ = o.nodes_;
    edges_ = o.edges_;
    graph_ = std::make_unique<Graph>(*o.graph_);
    node_words_ = o.node_words_;
    words_ = o.words_;
  }
  return *this;
}
SlamMap::SlamMap(SlamMap&&) noexcept = default;
SlamMap& SlamMap::operator=(SlamMap&&) noexcept = default;

int SlamMap::AddNode(Fingerprint fp, int step, std::string thumbnail) {
  MapNode n;
  n.id = static_cast<int>(nodes_.size());
  n.created_step = step;
  n.fingerprints.push_back(std::move(fp));
  n.fingerprint_steps.push_back(step);
  n.thumbnail = std::move(thumbnail);
  nodes_.push_back(std::move(n));
  boost::add_vertex(graph_->g);
  UpdateWords(nodes_.back().id);
  return nodes_.back().id;
}

void SlamMap::UpdateWords(int node) {
  std::set<std::string> now;
  for (const Fingerprint& fp : nodes_.at(node).fingerprints) {
    for (const auto& [name, data] : fp.ridges) {
      for (std::string& t : data->Terms()) now.insert(std::move(t));
    }
  }
  node_words_.resize(nodes_.size());
  for (const std::string& t : node_words_[node]) words_.Remove(t);
  node_words_[node].assign(now.begin(), now.end());
  for (const std::string& t : node_words_[node]) words_.Add(t);
  words_.documents = static_cast<int>(nodes_.size());
}

void SlamMap::AddEdge(int from, int to, EdgeKind kind, int step) {
  edges_.push_back({from, to, kind, step});
  boost::add_edge(static_cast<size_t>(from), static_cast<size_t>(to), static_cast<int>(edges_.size() - 1), graph_->g);
}

void SlamMap::AddToSet(int node, Fingerprint fp, int step, int max_size) {
  MapNode& n = nodes_.at(node);
  n.fingerprints.push_back(std::move(fp));
  n.fingerprint_steps.push_back(step);
  // Keep the creating fingerprint and the newest visits.
  while (max_size > 0 && static_cast<int>(n.fingerprints.size()) > max_size) {
    n.fingerprints.erase(n.fingerprints.begin() + 1);
    n.fingerprint_steps.erase(n.fingerprint_steps.begin() + 1);
  }
  UpdateWords(node);
}

void SlamMap::MarkAbsorbed(int node, int step) { nodes_.at(node).absorbed_steps.push_back(step); }

std::vector<int> SlamMap::Neighbours(int id) const {
  std::vector<int> out;
  const auto v = static_cast<Graph::Adjacency::vertex_descriptor>(id);
  for (auto [it, end] = boost::out_edges(v, graph_->g); it != end; ++it) out.push_back(static_cast<int>(boost::target(*it, graph_->g)));
  for (auto [it, end] = boost::in_edges(v, graph_->g); it != end; ++it) out.push_back(static_cast<int>(boost::source(*it, graph_->g)));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  out.erase(std::remove(out.begin(), out.end(), id), out.end());
  return out;
}

std::vector<int> SlamMap::LookAhead(int id) const {
  std::vector<int> out = Neighbours(id);
  out.insert(std::lower_bound(out.begin(), out.end(), id), id);
  return out;
}

bool SlamMap::HasEdge(int from, int to) const {
  return boost::edge(static_cast<size_t>(from), static_cast<size_t>(to), graph_->g).second;
}

bool SlamMap::operator==(const SlamMap& o) const {
  if (nodes_.size() != o.nodes_.size() || edges_.size() != o.edges_.size()) return false;
  for (size_t i = 0; i < edges_.size(); ++i) {
    const MapEdge &a = edges_[i], &b = o.edges_[i];
    if (a.from != b.from || a.to != b.to || a.kind != b.kind || a.step != b.step) return false;
  }
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const MapNode &a = nodes_[i], &b = o.nodes_[i];
    if (a.created_step != b.created_step || a.absorbed_steps != b.absorbed_steps ||
        a.fingerprint_steps != b.fingerprint_steps || a.thumbnail != b.thumbnail ||
        a.fingerprints.size() != b.fingerprints.size()) {
      return false;
    }
    for (size_t k = 0; k < a.fingerprints.size(); ++k) {
      if (EncodeFingerprint(a.fingerprints[k]) != EncodeFingerprint(b.fingerprints[k])) return false;
    }
  }
  return true;
}

}  // namespace splintr::slam
