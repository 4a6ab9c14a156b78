# Four tasks of tiny.yaml: two seeds x two comparison thresholds (tests/testbed/sweep_*).
scenarios: [tiny.yaml]
seeds: [1, 2]
grid:
  splintr.compare.threshold: [0.6, 0.7]
local: {jobs: 2}
slurm: {partition: debug, cpus_per_task: 1, mem_per_cpu_mb: 1500, time_limit: "00:20:00", retries: 1,
        poll_interval_s: 1}
