// Learned ridge weights (issue 13): instead of eq. 4.5's equal weights and 0.7 threshold, a
// logistic model of "same place" fitted on labelled same/different-place pairs,
//   P(same | s) = 1 / (1 + exp(-z)),   z = bias + Σ_included w_r s_r + Σ_excluded e_r,
// where s_r is ridge r's similarity and e_r the learned effect of ridge r being excluded
// (both sides empty, §4.1.7): the fallback procedure's role, learned instead of spreading
// the weight. The fit is L2-regularised logistic regression by Newton's method (IRLS),
// deterministic. `splintr fit-weights PAIRS --out weights.yaml` runs it; the profile loads
// the YAML through compare.weights_file.
//
// PAIRS is a CSV file, one pair per line after a header naming the columns:
//   label,keypoint,object,lines,color,text
//   1,0.833333,,0.686460,0.952214,
//   0,0.412000,0.5,0.357245,0.225892,0.835294
// label: 1 = the same place, 0 = different places; then each ridge's similarity in [0, 1]
// (RidgeOutcome::similarity) under the ridge names of the configuration, in any order, any
// subset; an empty field = the ridge was excluded. Blank lines and lines starting with '#'
// are skipped. The pairs must come from training worlds, never from a world being scored.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/options.h"

namespace splintr {

struct CompareReport;

struct LearnedWeights {
  double bias = 0.0;                       // z's constant term
  std::map<std::string, double> weights;   // ridge -> coefficient of its similarity (0 if absent)
  std::map<std::string, double> excluded;  // ridge -> z's term when it is excluded (0 if absent)
  double threshold = 0.5;                  // a match when P(same place) exceeds this, (0, 1):
                                           // 0.5 = the more likely of the two labels
  // How the fit went (written by fit-weights, informational).
  int pairs = 0, same_pairs = 0, iterations = 0;
  double lambda = 0.0;
  bool converged = false;

  double Weight(const std::string& ridge) const;
  double Excluded(const std::string& ridge) const;
  // Keys: bias, threshold, weights {ridge: w}, excluded {ridge: e}, fit {pairs, same_pairs,
  // lambda, iterations, converged}; ridges by their registered names.
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
  // Throws common::InputError naming the file, line and key on a bad file.
  static LearnedWeights FromFile(const std::string& path);
  std::string ToYaml() const;  // commented, loadable by FromFile
};

// Labelled pairs, as read from a PAIRS file.
struct PairTable {
  std::vector<std::string> ridges;                          // columns after the label
  std::vector<int> labels;                                  // 1 same place, 0 different
  std::vector<std::vector<std::optional<double>>> values;   // per pair, per ridge; nullopt = excluded
};

// Reads a PAIRS file; throws common::InputError naming file:line and the field on a bad header
// (no "label" first, an unknown or repeated ridge), label or value (not in [0, 1]).
PairTable ReadPairs(const std::string& path);
// The header line and one pair's line of a PAIRS file (for the testbed's training runs).
std::string PairsHeader(const std::vector<std::string>& ridges);
std::string PairsRow(int label, const CompareReport& report, const std::vector<std::string>& ridges);

struct FitOptions {
  // L2 penalty (λ/2)·|β|² on every coefficient but the bias: a Gaussian prior of standard
  // deviation 1/√λ ≈ 3.2 per coefficient, weakly informative for features in [0, 1] (in the
  // spirit of Gelman et al. 2008, "A weakly informative default prior distribution for
  // logistic ... models"); it keeps the fit finite when the pairs are separable and pins
  // coefficients the data cannot identify (an always-included ridge's excluded term) at 0.
  double lambda = 0.1;         // >= 0
  int max_iterations = 100;    // Newton steps, [1, 10000]
  double tolerance = 1e-10;    // stop when no coefficient moves more than this, > 0
  void Visit(common::OptionsVisitor& v);
  std::string Validate() const;
};

struct FitResult {
  LearnedWeights weights;
  // Every coefficient: "bias", then "<ridge>" and "<ridge> excluded" per ridge, with its
  // standard error from the inverse of the penalised Hessian (observed information).
  std::vector<std::string> names;
  std::vector<double> coefficients, standard_errors;
  double log_loss = 0.0;   // mean negative log-likelihood of the pairs under the fit
  double accuracy = 0.0;   // fraction of pairs on the right side of `threshold`
};

// Fits the model by Newton's method from β = 0 (deterministic: sums in pair order, no
// threads). Throws common::InputError naming `source` when a label class is missing.
FitResult FitLogistic(const PairTable& pairs, const FitOptions& options = {}, const std::string& source = "<pairs>");

}  // namespace splintr
