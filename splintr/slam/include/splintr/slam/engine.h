// SPLINTR's topological SLAM engine (thesis ch. 5) as a state machine:
//   Event Step(options, similarity, &state, fp_Input)
// The state (map + belief) is one value that can be printed, saved and compared; each step
// is a function of (state, input fingerprint). The similarity of an input to map nodes comes
// through NodeSimilarity, so a test can script it and a run can be replayed.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/options.h"
#include "splintr/compare.h"
#include "splintr/config.h"
#include "splintr/slam/candidate_index.h"
#include "splintr/slam/map.h"
#include "splintr/slam/store_options.h"

namespace splintr::slam {

// Which nodes a whole-map search (loop detection §5.2.2, the kidnapped-robot search §5.2.3)
// compares in full: every node (the thesis), or the candidate index's top K (issue 15,
// candidate_index.h) plus the current node's look-ahead set.
enum class Candidates { kExhaustive = 0, kIndex = 1 };

struct SlamOptions {
  bool kidnap_search = true;     // §5.2.3: when nothing in the look-ahead matches, search the whole
                                 // map before declaring a new node (thesis: built, but off in its
                                 // experiments; on by default here)
  bool fingerprint_sets = false; // §6.2.1: a matched node keeps the visit's fingerprint in a set
  int max_set_size = 8;          // fingerprints kept per node with sets on, [1, 1000]; the
                                 // creating one and the newest visits (thesis: no number)
  int max_sll_steps = 20;        // §5.2.4 sets no limit; ours: after this many steps without a
                                 // decision SLL ends as a false alarm; 0 = unlimited
  int top_k = 10;                // similarities recorded per event (all matches are kept too), >= 1
  bool localize_only = false;    // a read-only map: never add nodes or edges, only localize
  // Temporal consistency (ours, issue 13): loop detection closes a loop on a single candidate
  // only when this many consecutive steps agree on it, each step's best match (the nodes
  // created meanwhile aside) in the look-ahead set of the previous step's; until then the
  // inputs are mapped as new nodes. 0 = off = the thesis (1 is the same: one step agrees).
  // ORB-SLAM accepts a loop candidate once three consecutive keyframes agree on it
  // (Mur-Artal, Montiel & Tardós 2015, §VI-A); [0, 100].
  int closure_consistency_steps = 0;
  // Whole-map searches: exhaustive (the thesis, and the default: every thesis table and test
  // uses it) or index (issue 15: the candidate index's top K, then the full comparison).
  Candidates candidates = Candidates::kExhaustive;
  CandidateIndexOptions index;  // slam.index: with candidates = index
  MapStoreOptions store;        // slam.store: the map store (descriptors on disk, issue 15)
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

enum class Behaviour {
  kLoopDetection,          // §5.2.2: exploring, compare against every node
  kPathFollowing,          // §5.2.3: on a mapped path, compare against the look-ahead set
  kAmbiguousPath,          // §5.2.3 case 3: several look-ahead matches, union look-ahead
  kSequenceLocalization,   // §5.2.4: several loop-closure candidates under verification
};
const char* BehaviourName(Behaviour b);

enum class Decision {
  kFirstNode,       // the empty map's first node
  kNewNode,         // loop detection found no match: a new node linked to currentActiveLocation
  kLoopClosed,      // loop detection found one match: loop edge, move there, follow the path
  kSelfLoop,        // the best of the matches is currentActiveLocation: self-loop, follow the path
  kPathFollowed,    // one look-ahead match: moved there
  kAmbiguousPath,   // several look-ahead matches: ambiguous path, most likely kept
  kSteppedOffPath,  // no look-ahead match (and no relocalization): a new node
  kRelocalized,     // kidnapped-robot search found the robot elsewhere in the map
  kSllStarted,      // several loop-closure matches: sequence landmark localization
  kSllContinued,    // SLL goes on with the surviving candidates
  kSllResolved,     // SLL: one candidate left, it closes the loop
  kSllConsensus,    // SLL: candidates agree on the present node; loop closed at the most likely
  kSllEliminated,   // SLL: none left, false alarm; the accumulated inputs chained onto the anchor
  kSllTimedOut,     // SLL: max_sll_steps without a decision, handled as a false alarm
  kUnknownPlace,    // localize_only: the input matches nothing (no node is added)
  kClosurePending,  // closure_consistency_steps: a loop-closure candidate awaits confirmation by
                    // later steps; the input became a new node linked to currentActiveLocation
};
const char* DecisionName(Decision d);
std::optional<Decision> DecisionFromName(const std::string& name);  // nullopt: unknown
// True for the decisions that put the robot at an existing node (the event's node): loop
// closed, self-loop, path followed, ambiguous path, relocalized, SLL resolved or consensus.
bool MovesToExistingNode(Decision d);

// The similarity of the input to one map node.
struct NodeScore {
  int node = -1;
  double total = 0.0;   // eq. 4.5 (best over the node's fingerprint set)
  bool match = false;   // total above the match threshold
  std::vector<std::pair<std::string, std::optional<double>>> ridges;  // per ridge; nullopt = excluded
  std::vector<std::string> warnings;                                   // §4.2 rules
  int view_rotation = 0;  // the input's views rotated by this many positions scored best
                          // (compare.view_arrangements; 0 = as stored, -1 = no rotation)
};

// One whole-map search in index mode (SlamOptions::candidates): what it compared and, with
// slam.index.measure_recall, what the exhaustive search would have matched.
struct IndexSearch {
  int candidates = 0;              // nodes compared in full (the top K and the look-ahead set)
  bool measured = false;           // measure_recall: `exhaustive` and `missed` are filled
  std::vector<int> exhaustive;     // every node the exhaustive search scores a match, ascending
  std::vector<int> missed;         // of those, not among the candidates
  // Per node of `exhaustive`: its rank in the whole fused list (1 = first; what a larger K
  // would have reached), 0 when the look-ahead set held it, -1 when no source ranked it.
  std::vector<int> ranks;
  bool operator==(const IndexSearch& o) const = default;
};

// One loop-closure candidate of sequence landmark localization (§5.2.4).
struct SllCandidate {
  int candidate = -1;              // the node that matched the input that started SLL
  double similarity = 0.0;         // its similarity then ("most likely" = the highest)
  std::vector<int> heads;          // nodes of its line matched at the latest step, best first
  std::vector<std::vector<int>> line;  // heads at every SLL step: its ancestor line
  bool operator==(const SllCandidate& o) const = default;
};

// A loop closure awaiting temporal confirmation (SlamOptions::closure_consistency_steps).
struct PendingClosure {
  std::vector<int> chain;  // the candidate each pending step matched, oldest first; empty = none
  std::vector<int> trail;  // the nodes those steps' inputs became (not candidates themselves)
  bool operator==(const PendingClosure& o) const = default;
};

struct PendingInput {
  int step = 0;
  Fingerprint fingerprint;
  std::string thumbnail;
};

// Where the robot believes it is (thesis §5.2): everything but the map.
struct Belief {
  int step = -1;                   // the last input step processed
  Behaviour behaviour = Behaviour::kLoopDetection;
  int current = -1;                // currentActiveLocation (-1: none yet)
  int previous = -1;               // previousActiveLocation
  std::vector<int> look_ahead;     // the ambiguous path's look-ahead set (kAmbiguousPath)
  int most_likely = -1;            // the ambiguous path's best match
  std::vector<SllCandidate> candidates;  // SLL candidates with their ancestor lines
  int sll_anchor = -1;             // the node before the loop detection check that started SLL
  bool sll_from_kidnap = false;    // SLL started by the kidnapped-robot search: no loop edge
  std::vector<PendingInput> accumulated;  // inputs accumulated during SLL
  double keypoint_sum = 0.0;       // keypoints of every input so far (running average, §4.1.1)
  int inputs = 0;                  // inputs so far
  PendingClosure pending_closure;  // closure_consistency_steps: the closure awaiting confirmation
  int closures_rejected = 0;       // pending closures later steps did not confirm, so far
  bool operator==(const Belief& o) const;
};

// The belief as JSON and back (accumulated inputs excluded: they are fingerprints, which the
// map store keeps in their own table). FromJson throws common::InputError naming `source` on bad JSON.
void BeliefToJson(const Belief& b, nlohmann::json* out);
Belief BeliefFromJson(const nlohmann::json& j, const std::string& source);

struct SlamState {
  SlamMap map;
  Belief belief;
  bool operator==(const SlamState& o) const { return belief == o.belief && map == o.map; }
  // The belief and the map's structure, as JSON (fingerprints summarised by their counts).
  void ToJson(nlohmann::json* out) const;
  std::string ToString() const;
};

struct Event {
  int step = 0;
  Behaviour before = Behaviour::kLoopDetection, after = Behaviour::kLoopDetection;
  Decision decision = Decision::kNewNode;
  int node = -1;                   // the node moved to or created (-1: none, e.g. during SLL)
  std::vector<int> candidates;     // SLL candidates, or the ambiguous path's matches
  std::vector<int> created;        // nodes created this step
  std::vector<MapEdge> edges;      // edges added this step
  std::vector<NodeScore> scores;   // best first: every match and at least top_k of the compared
  int compared = 0;                // nodes compared this step
  std::vector<std::string> warnings;  // §4.2 warnings of the matches
  std::vector<int> rejected_closure;  // the candidate chain of a pending closure this step did
                                      // not confirm (rejected; counted in the belief); empty: none
  std::vector<IndexSearch> index_searches;  // index mode: each whole-map search of the step
  // JSON keys as the members; "rejected_closure" and "index_searches" only when not empty.
  void ToJson(nlohmann::json* out) const;
};

// The similarity of an input to map nodes. The real one compares fingerprints; a test can
// script it to drive the state machine.
class NodeSimilarity {
 public:
  virtual ~NodeSimilarity() = default;
  // One score per entry of `nodes`, in order.
  virtual std::vector<NodeScore> Score(const SlamMap& map, const std::vector<int>& nodes, const Fingerprint& input,
                                       int step, const CompareContext& context) const = 0;
};

// Fingerprint comparison (§4.1.6) over each node's fingerprint set, the best total per node,
// in parallel over nodes (deterministic: results are placed by index).
class FingerprintSimilarity : public NodeSimilarity {
 public:
  explicit FingerprintSimilarity(const Config& config);  // not owned; must outlive this
  std::vector<NodeScore> Score(const SlamMap& map, const std::vector<int>& nodes, const Fingerprint& input, int step,
                               const CompareContext& context) const override;

 private:
  // The best over node `id`'s fingerprint set.
  void ScoreOne(const SlamMap& map, int id, const Fingerprint& input, const CompareContext& context,
                NodeScore* score) const;
  const Config& config_;
};

// The comparison context of the next step: the running keypoint average of the inputs so far
// (§4.1.1) and the map's word frequencies (points into state->map; valid while it is unchanged).
CompareContext CompareContextOf(const SlamState& state);

// One SLAM step for input step `state->belief.step + 1`. With options.candidates = index,
// `index` (not owned) is the candidate index of state->map, and the step adds the nodes it
// creates to it; it must be non-null then (std::invalid_argument otherwise). Ignored in
// exhaustive mode (pass null).
Event Step(const SlamOptions& options, const NodeSimilarity& similarity, SlamState* state, Fingerprint input,
           std::string thumbnail = "", CandidateIndex* index = nullptr);

// The candidate index of a map (options.index.loaded must be set): every node's keys from its
// creating fingerprint, the BoW vectors from `bow_records` when given (MapStore::BowRecords).
std::unique_ptr<CandidateIndex> BuildCandidateIndex(const SlamOptions& options, const SlamMap& map,
                                                    const std::map<int, std::string>& bow_records = {},
                                                    const std::string& source = "<map>");

}  // namespace splintr::slam
