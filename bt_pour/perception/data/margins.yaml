# Uncertainty margins of perceived proxies (written by the bench in `source`; do not hand-edit).
source: bench/bench_perception_trials.py --write-margins
measured: '2026-12-13'
detector: color
worlds: bt_pour.eval.worlds, families t1,t2,t3,t4,fruit, seeds 0-9
mount:
  position:
  - 1.05
  - 0.0
  - 1.0
  look_at:
  - 0.4
  - 0.0
  - 0.1
statistic: per perceived class, p95 over matched objects of the growth making the
  proxy enclose the truth
classes:
  bottle:
    footprint_m: 0.004
    height_m: 0.001
    samples: 10
  bowl:
    footprint_m: 0.0071
    height_m: 0.0029
    samples: 37
  box:
    footprint_m: 0.0042
    height_m: 0.0002
    samples: 6
  cup:
    footprint_m: 0.0053
    height_m: 0.0023
    samples: 108
  fruit:
    footprint_m: 0.0046
    height_m: 0.0033
    samples: 31
  obstacle:
    footprint_m: 0.0457
    height_m: 0.0329
    samples: 12
