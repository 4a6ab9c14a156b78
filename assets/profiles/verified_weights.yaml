# SPLINTR learned ridge weights (splintr fit-weights; splintr/include/splintr/learned_weights.h):
#   P(same place) = 1 / (1 + exp(-z)), z = bias + sum of weight x similarity over the ridges
#   taking part + sum of `excluded` over the ridges excluded (both sides empty).
bias: -11.673408029153709  # z's constant term; P(same place) = 1 / (1 + exp(-z))
threshold: 0.5  # a match when P(same place) exceeds this, (0, 1)
weights:  # coefficient of each ridge's similarity when the ridge takes part
  keypoint: 2.2347239175239233  # per unit of similarity
  object: 0.0  # per unit of similarity
  lines: 2.7997792963933517  # per unit of similarity
  color: 6.6246632494799895  # per unit of similarity
  text: 3.7718930525919765  # per unit of similarity
excluded:  # z's term when a ridge is excluded (both sides empty, thesis 4.1.7)
  keypoint: 0.0  # added to z when excluded
  object: 2.4052115765896424e-21  # added to z when excluded
  lines: 0.0  # added to z when excluded
  color: 0.0  # added to z when excluded
  text: 1.0152937331011618  # added to z when excluded
fit:  # how the fit went (splintr fit-weights; informational)
  pairs: 3112  # labelled pairs fitted
  same_pairs: 187  # of those, same-place pairs
  lambda: 0.1  # L2 penalty
  iterations: 10  # Newton steps
  converged: true  # the last step moved no coefficient more than the tolerance
