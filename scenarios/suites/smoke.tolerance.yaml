# Tolerances for the smoke-suite regressions in CI: `bevsim regress scenarios/suites/smoke.yaml`
# with `--policy idm`, and with `--policy track --background replay`.
# A metric regresses when it gets worse by more than max(abs, rel * |baseline|).
default: {abs: 0.05, rel: 0.05}
metrics:
  "CR@*": {abs: 0}        # any new collision is a regression
  "OR@*": {abs: 0}
  "ORda@*": {abs: 0}
  "red_light@*": {abs: 0}
  "progress@*": {abs: 2.0, rel: 0.02, better: higher}
  "planner_ok_share@*": {abs: 0.01}  # higher is better (regress knows)
