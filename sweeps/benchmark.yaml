# The benchmark of issue 16: 20 generated buildings, five of each style, with three kidnaps
# onto mapped ground each (60 in all), mapped by both profiles and scored beside every
# baseline. The seeds 1001-1020 are used by nothing else: no weight, vocabulary or threshold of
# the project was fitted on these buildings (the training worlds are those of scenarios/training/).
#   splintr-sim sweep sweeps/benchmark.yaml --out runs/benchmark [--backend slurm]
#   splintr-sim aggregate runs/benchmark
generated:
  seeds: {from: 1001, to: 1020}
  styles: [office, school, lab, hospital]
  world: {size: small}
  route: {revisit_share: 0.3, kidnaps: 3}
  scenario: benchmark_scenario.yaml
local: {jobs: 0}
slurm: {cpus_per_task: 1, mem_per_cpu_mb: 4096, time_limit: "04:00:00", retries: 1}
