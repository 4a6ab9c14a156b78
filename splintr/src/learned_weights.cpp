#include "splintr/learned_weights.h"

// The fit must not depend on thread scheduling: Eigen's products stay single-threaded.
#define EIGEN_DONT_PARALLELIZE
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "common/errors.h"
#include "common/file.h"
#include "common/format.h"
#include "registry.h"
#include "splintr/compare.h"

namespace splintr {

// ---- The weights file ---------------------------------------------------------------------
double LearnedWeights::Weight(const std::string& ridge) const {
  const auto it = weights.find(ridge);
  return it == weights.end() ? 0.0 : it->second;
}

double LearnedWeights::Excluded(const std::string& ridge) const {
  const auto it = excluded.find(ridge);
  return it == excluded.end() ? 0.0 : it->second;
}

void LearnedWeights::Visit(common::OptionsVisitor& v) {
  v.Field("bias", &bias, "z's constant term; P(same place) = 1 / (1 + exp(-z))");
  v.Field("threshold", &threshold, "a match when P(same place) exceeds this, (0, 1)");
  const auto& registry = internal::RidgeRegistry();
  v.Section("weights", "coefficient of each ridge's similarity when the ridge takes part", [&](common::OptionsVisitor& s) {
    for (const auto& r : registry) s.Field(r.name, &weights[r.name], "per unit of similarity");
  });
  v.Section("excluded", "z's term when a ridge is excluded (both sides empty, thesis 4.1.7)", [&](common::OptionsVisitor& s) {
    for (const auto& r : registry) s.Field(r.name, &excluded[r.name], "added to z when excluded");
  });
  v.Section("fit", "how the fit went (splintr fit-weights; informational)", [&](common::OptionsVisitor& s) {
    s.Field("pairs", &pairs, "labelled pairs fitted");
    s.Field("same_pairs", &same_pairs, "of those, same-place pairs");
    s.Field("lambda", &lambda, "L2 penalty");
    s.Field("iterations", &iterations, "Newton steps");
    s.Field("converged", &converged, "the last step moved no coefficient more than the tolerance");
  });
}

std::string LearnedWeights::Validate() const {
  if (!(threshold > 0 && threshold < 1)) return common::CheckRange("threshold", threshold, 1e-9, 1 - 1e-9);
  for (const auto& [name, w] : weights) {
    if (!std::isfinite(w)) return "weights." + name + " = " + common::FormatShortest(w) + ": must be finite";
  }
  for (const auto& [name, e] : excluded) {
    if (!std::isfinite(e)) return "excluded." + name + " = " + common::FormatShortest(e) + ": must be finite";
  }
  return std::isfinite(bias) ? "" : "bias: must be finite";
}

LearnedWeights LearnedWeights::FromFile(const std::string& path) {
  LearnedWeights w;
  common::LoadValidated(common::ReadYamlFile(path), path, "",
                        [&w](common::OptionsVisitor& v) { w.Visit(v); }, [&w] { return w.Validate(); });
  return w;
}

std::string LearnedWeights::ToYaml() const {
  LearnedWeights copy = *this;
  return "# SPLINTR learned ridge weights (splintr fit-weights; splintr/include/splintr/learned_weights.h):\n"
         "#   P(same place) = 1 / (1 + exp(-z)), z = bias + sum of weight x similarity over the ridges\n"
         "#   taking part + sum of `excluded` over the ridges excluded (both sides empty).\n" +
         common::DumpYaml([&copy](common::OptionsVisitor& v) { copy.Visit(v); });
}

// ---- PAIRS files --------------------------------------------------------------------------
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  for (char ch : line) {
    if (ch == ',') {
      out.push_back(field);
      field.clear();
    } else if (ch != '\r') {
      field += ch;
    }
  }
  out.push_back(field);
  for (std::string& f : out) {
    const size_t a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
    f = a == std::string::npos ? "" : f.substr(a, b - a + 1);
  }
  return out;
}

std::optional<double> ParseNumber(const std::string& s) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace

PairTable ReadPairs(const std::string& path) {
  std::istringstream in(common::ReadFile(path));
  PairTable t;
  std::string line;
  int number = 0;
  bool header = false;
  std::vector<std::string> known;
  for (const auto& r : internal::RidgeRegistry()) known.emplace_back(r.name);
  while (std::getline(in, line)) {
    ++number;
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> f = SplitCsv(line);
    if (f.size() == 1 && f[0].empty()) continue;
    if (!f[0].empty() && f[0][0] == '#') continue;
    // The header: label, then ridge names.
    if (!header) {
      if (f[0] != "label") throw common::InputError(where, "header", f[0], "the first column must be 'label'");
      for (size_t i = 1; i < f.size(); ++i) {
        if (std::find(known.begin(), known.end(), f[i]) == known.end()) {
          throw common::InputError(where, "header", f[i], "unknown ridge");
        }
        if (std::find(t.ridges.begin(), t.ridges.end(), f[i]) != t.ridges.end()) {
          throw common::InputError(where, "header", f[i], "repeated ridge");
        }
        t.ridges.push_back(f[i]);
      }
      header = true;
      continue;
    }
    // A pair: its label and each ridge's similarity or nothing.
    if (f.size() != t.ridges.size() + 1) {
      throw common::InputError(where, "", std::to_string(f.size()) + " fields",
                               "expected " + std::to_string(t.ridges.size() + 1) + " fields (label and each ridge)");
    }
    if (f[0] != "0" && f[0] != "1") throw common::InputError(where, "label", f[0], "must be 0 or 1");
    t.labels.push_back(f[0] == "1" ? 1 : 0);
    std::vector<std::optional<double>> row;
    for (size_t i = 1; i < f.size(); ++i) {
      if (f[i].empty()) {
        row.push_back(std::nullopt);
        continue;
      }
      const std::optional<double> v = ParseNumber(f[i]);
      if (!v || *v < 0 || *v > 1) throw common::InputError(where, t.ridges[i - 1], f[i], "must be a similarity in [0, 1] or empty");
      row.push_back(v);
    }
    t.values.push_back(std::move(row));
  }
  if (!header) throw common::InputError(path, "header", "", "no header line (label,<ridge>,...)");
  return t;
}

std::string PairsHeader(const std::vector<std::string>& ridges) {
  std::string s = "label";
  for (const std::string& r : ridges) s += "," + r;
  return s;
}

std::string PairsRow(int label, const CompareReport& report, const std::vector<std::string>& ridges) {
  std::string s = label ? "1" : "0";
  for (const std::string& name : ridges) {
    const RidgeReport* r = report.Find(name);
    s += ",";
    if (r && r->outcome.included) s += common::FormatShortest(r->outcome.similarity);
  }
  return s;
}

// ---- The fit ------------------------------------------------------------------------------
void FitOptions::Visit(common::OptionsVisitor& v) {
  v.Field("lambda", &lambda, "L2 penalty on every coefficient but the bias, >= 0");
  v.Field("max_iterations", &max_iterations, "Newton steps, [1, 10000]");
  v.Field("tolerance", &tolerance, "stop when no coefficient moves more than this, > 0");
}

std::string FitOptions::Validate() const {
  return common::FirstError({common::CheckMin("lambda", lambda, 0), common::CheckRange("max_iterations", max_iterations, 1, 10000),
                             common::CheckPositive("tolerance", tolerance)});
}

namespace {

// Penalised negative log-likelihood, numerically stable: log(1 + e^η) - yη.
double Objective(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& beta, const Eigen::VectorXd& penalty) {
  const Eigen::VectorXd eta = x * beta;
  double f = 0.0;
  for (Eigen::Index i = 0; i < eta.size(); ++i) {
    const double e = eta[i];
    f += (e > 0 ? e + std::log1p(std::exp(-e)) : std::log1p(std::exp(e))) - y[i] * e;
  }
  return f + 0.5 * beta.dot(penalty.cwiseProduct(beta));
}

Eigen::VectorXd Sigmoid(const Eigen::VectorXd& eta) {
  return eta.unaryExpr([](double e) { return 1.0 / (1.0 + std::exp(-e)); });
}

}  // namespace

FitResult FitLogistic(const PairTable& pairs, const FitOptions& options, const std::string& source) {
  common::ThrowIfInvalid(options.Validate(), source, "fit");
  const int n = static_cast<int>(pairs.labels.size());
  const int r = static_cast<int>(pairs.ridges.size());
  int same = 0;
  for (int label : pairs.labels) same += label;
  if (same == 0 || same == n) {
    throw common::InputError(source, "label", std::to_string(same) + " of " + std::to_string(n) + " same-place",
                             "needs both same-place and different-place pairs");
  }

  // The design: 1, each ridge's similarity (0 when excluded), each ridge's "excluded" indicator.
  FitResult out;
  out.names = {"bias"};
  for (const std::string& name : pairs.ridges) out.names.push_back(name);
  for (const std::string& name : pairs.ridges) out.names.push_back(name + " excluded");
  const int d = 1 + 2 * r;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, d);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    y[i] = pairs.labels[i];
    x(i, 0) = 1.0;
    for (int k = 0; k < r; ++k) {
      const std::optional<double>& v = pairs.values[i][k];
      if (v) {
        x(i, 1 + k) = *v;
      } else {
        x(i, 1 + r + k) = 1.0;
      }
    }
  }
  // A column that is zero for every pair says nothing: its coefficient stays 0.
  std::vector<int> used;
  for (int j = 0; j < d; ++j) {
    if (x.col(j).cwiseAbs().maxCoeff() > 0) used.push_back(j);
  }
  Eigen::MatrixXd xu(n, static_cast<Eigen::Index>(used.size()));
  Eigen::VectorXd penalty(static_cast<Eigen::Index>(used.size()));
  for (size_t j = 0; j < used.size(); ++j) {
    xu.col(static_cast<Eigen::Index>(j)) = x.col(used[j]);
    penalty[static_cast<Eigen::Index>(j)] = used[j] == 0 ? 0.0 : options.lambda;
  }

  // Newton's method (IRLS) with step halving, from zero.
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(xu.cols());
  Eigen::MatrixXd hessian;
  int iterations = 0;
  bool converged = false;
  auto hessian_at = [&](const Eigen::VectorXd& b) {
    const Eigen::VectorXd p = Sigmoid(xu * b);
    const Eigen::VectorXd w = p.cwiseProduct(Eigen::VectorXd::Ones(p.size()) - p);
    Eigen::MatrixXd h = xu.transpose() * w.asDiagonal() * xu;
    h.diagonal() += penalty;
    return std::make_pair(p, h);
  };
  double f = Objective(xu, y, beta, penalty);
  while (iterations < options.max_iterations) {
    ++iterations;
    const auto [p, h] = hessian_at(beta);
    const Eigen::VectorXd grad = xu.transpose() * (p - y) + penalty.cwiseProduct(beta);
    const Eigen::VectorXd step = h.ldlt().solve(grad);
    double t = 1.0;
    Eigen::VectorXd next = beta - step;
    double f_next = Objective(xu, y, next, penalty);
    while (!(f_next <= f) && t > 1e-10) {
      t *= 0.5;
      next = beta - t * step;
      f_next = Objective(xu, y, next, penalty);
    }
    const double moved = (next - beta).cwiseAbs().maxCoeff();
    beta = next;
    f = f_next;
    if (moved < options.tolerance) {
      converged = true;
      break;
    }
  }
  hessian = hessian_at(beta).second;
  const Eigen::MatrixXd covariance = hessian.ldlt().solve(Eigen::MatrixXd::Identity(hessian.rows(), hessian.cols()));

  // Back to one coefficient per design column, and the weights file.
  out.coefficients.assign(d, 0.0);
  out.standard_errors.assign(d, 0.0);
  for (size_t j = 0; j < used.size(); ++j) {
    out.coefficients[used[j]] = beta[static_cast<Eigen::Index>(j)];
    out.standard_errors[used[j]] = std::sqrt(std::max(0.0, covariance(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j))));
  }
  LearnedWeights& w = out.weights;
  w.bias = out.coefficients[0];
  for (int k = 0; k < r; ++k) {
    w.weights[pairs.ridges[k]] = out.coefficients[1 + k];
    w.excluded[pairs.ridges[k]] = out.coefficients[1 + r + k];
  }
  w.pairs = n;
  w.same_pairs = same;
  w.lambda = options.lambda;
  w.iterations = iterations;
  w.converged = converged;

  // How well it fits the pairs it was fitted on.
  const Eigen::VectorXd p = Sigmoid(xu * beta);
  int right = 0;
  for (int i = 0; i < n; ++i) right += ((p[i] > w.threshold) == (y[i] > 0.5)) ? 1 : 0;
  out.log_loss = (f - 0.5 * beta.dot(penalty.cwiseProduct(beta))) / n;
  out.accuracy = static_cast<double>(right) / n;
  return out;
}

}  // namespace splintr
