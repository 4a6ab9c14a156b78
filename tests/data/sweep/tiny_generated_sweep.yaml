# Two generated buildings (issue 16), a small office and a small lab, each driven for four
# stops of its generated route (tests/testbed/sweep_run_test.cpp).
generated:
  seeds: [5, 6]
  styles: [office, lab]
  world: {size: small}
  route: {revisit_share: 0.3, kidnaps: 1}
  scenario: tiny_generated.yaml
local: {jobs: 2}
