// One interface for every ridge of the fingerprint (thesis ch. 3): extract(scene) ->
// ridge data, compare(input, map) -> similarity in [0, 1], a feature count for the
// fallback procedure (§3.7, §4.1.7), and serialisation. The metric belongs to the ridge,
// and so does what re-arranging the views does to its data. Adding a ridge touches its own
// files and one line of registry.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/options.h"
#include "splintr/compare_context.h"
#include "splintr/view_layout.h"

namespace splintr {

class ByteWriter;
class ByteReader;
struct FusedScene;

// What a map's candidate index (splintr/slam/candidate_index.h, issue 15) keys a ridge's data
// by, so the index never needs to know the ridge. Any part may be empty.
struct RetrievalKeys {
  int descriptor_length = 0;          // bytes per local descriptor (SIFT: 128); 0 = none
  std::vector<uint8_t> descriptors;   // row-major local descriptors, quantised into visual words
  std::vector<std::string> terms;     // discrete terms matched exactly (words read, object names)
  std::vector<float> histogram;       // a dense vector compared by correlation (colour)
};

class RidgeData;

// Where a ridge's data can be read again whole (a map store's fingerprint, issue 15): data
// that pages drops its heavy part from memory and loads it from here when it is needed.
class RidgeSource {
 public:
  virtual ~RidgeSource() = default;
  // The data, decoded again; throws common::InputError naming the store when it cannot be read.
  virtual std::shared_ptr<const RidgeData> Load() const = 0;
  // Where it is, for errors: e.g. "map.db (node 3 step 7)".
  virtual std::string Name() const = 0;
};

// What a ridge extracted from one scene. Immutable once built and shared between copies
// of a fingerprint.
class RidgeData {
 public:
  virtual ~RidgeData() = default;
  // The ridge's statistical count (§3.7): keypoints, objects, sentences, lines; the colour
  // ridge counts pixels. Zero means "no features of this type".
  virtual int FeatureCount() const = 0;
  virtual void Serialize(ByteWriter& out) const = 0;
  // A JSON summary (counts, names, text) for the CLI (`splintr fingerprint --json`).
  virtual void ToJson(nlohmann::json* out) const = 0;
  // A description for display (the run report's node panel, thesis §6.2.2), in generic parts
  // that a viewer renders without knowing the ridge:
  //   {"summary": "347 SIFT keypoints",        one line
  //    "empty": false,                         true: nothing of this kind was found
  //    "parts": [                              in display order; may be absent
  //      {"kind": "bars", "label": "orientation (0–360°, 30° bins)", "values": [..],
  //       "colors": ["#rrggbb", ..]},          colours optional, one per bar
  //      {"kind": "list", "label": "", "items": ["..", ..], "quoted": false}]}
  // describe.h (splintr/src) builds these parts.
  virtual void Describe(nlohmann::json* out) const = 0;
  // Terms for document frequencies over a map (CompareContext::word_frequencies): the text
  // ridge's words, upper case, each once. Default: none.
  virtual std::vector<std::string> Terms() const { return {}; }
  // The keys a candidate index retrieves this data by. Default: none.
  virtual RetrievalKeys Keys() const { return {}; }
  // True when Keys() holds local descriptors only (no terms, no histogram), so an index that
  // has their words already (a stored BoW vector) need not ask (a paged ridge would load).
  virtual bool DescriptorKeysOnly() const { return false; }
  // The data is stored at `source` too: a ridge that pages (Ridge::Pageable) may now keep its
  // heavy part in the page cache only (page_cache.h). Its value never changes. Default: kept.
  virtual void Spill(std::shared_ptr<const RidgeSource> source) const { (void)source; }
};

// A ridge similarity in [0, 1] with its named sub-similarities (e.g. lines: "ori", "color").
struct RidgeSimilarity {
  double value = 0.0;
  std::vector<std::pair<std::string, double>> parts;
  // Non-empty: evidence that the two places differ whatever the similarity, e.g. "room
  // numbers 1101 / 1103" from the text ridge; compare.conflicts decides what it does.
  std::string conflict;
};

// How a ridge comparison is made beyond the two ridges' data: both fingerprints' views, the
// arrangements of the input's views to compare under, and the caller's running statistics.
// Every reference is not owned and outlives the call.
struct RidgeComparison {
  const ViewLayout& input_views;
  const ViewLayout& map_views;
  const std::vector<ViewOrder>& orders;  // orders[0] is the identity (the input as stored)
  const CompareContext& context;
};

class Ridge {
 public:
  virtual ~Ridge() = default;
  // Key in YAML, JSON and the fingerprint file: "keypoint", "object", "lines", "color", "text".
  virtual const char* Name() const = 0;
  // Label in the thesis's fngReport: "key", "obj", "lines", "colorhist", "text".
  virtual const char* ReportName() const = 0;
  // The colour ridge always takes part (§4.1.7); others are excluded when both sides are empty.
  virtual bool AlwaysIncluded() const { return false; }
  // The keypoint ridge's weight follows the input's keypoint count (§4.1.1).
  virtual bool DynamicWeight() const { return false; }

  virtual std::shared_ptr<const RidgeData> Extract(const FusedScene& scene) const = 0;
  // Similarity of the input fingerprint's ridge to a map fingerprint's ridge. Both have
  // FeatureCount() > 0 (the fallback procedure handles the empty cases).
  virtual RidgeSimilarity Compare(const RidgeData& input, const RidgeData& map) const = 0;

  // The data with its views re-arranged: position p of the result shows stored view
  // order[p] of `layout`. Default: `data` itself, for ridges whose comparison does not depend
  // on where in the fused image a feature lies (colour and line histograms, the text's
  // sentences). The object ridge re-orders its left-to-right acronym; the keypoint ridge
  // moves its keypoints with their views.
  virtual std::shared_ptr<const RidgeData> Rearranged(const std::shared_ptr<const RidgeData>& data,
                                                      const ViewLayout& layout, const ViewOrder& order) const {
    (void)layout;
    (void)order;
    return data;
  }
  // One similarity per arrangement in `how.orders`: the input with its views in that order
  // against the map. Default: Compare() of Rearranged() input, computed once for the orders
  // Rearranged() leaves the data as it is. The keypoint ridge overrides it to match
  // descriptors once and verify geometry per arrangement, the text ridge to weigh words by
  // the context's frequencies.
  virtual std::vector<RidgeSimilarity> CompareArranged(const std::shared_ptr<const RidgeData>& input,
                                                       const RidgeData& map, const RidgeComparison& how) const;
  virtual std::shared_ptr<const RidgeData> Deserialize(ByteReader& in) const = 0;
  // Paging (issue 15): whether the ridge's data can live on disk, and data that does from the
  // start, with its feature count (a map opened with descriptors on disk). Default: no.
  virtual bool Pageable() const { return false; }
  virtual std::shared_ptr<const RidgeData> Paged(int feature_count, std::shared_ptr<const RidgeSource> source) const {
    (void)feature_count;
    (void)source;
    return nullptr;
  }

  // Describes a copy of the ridge's options (for config dumps).
  virtual void DescribeOptions(common::OptionsVisitor& v) const = 0;
};

}  // namespace splintr
