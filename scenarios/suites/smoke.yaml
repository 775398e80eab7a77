# The smoke suite: every bundled scenario, short, one seed. Runs in seconds.
name: smoke
scenarios:
  - ../intersection/intersection.yaml
  - ../grid3/grid3.yaml
  - ../highway/highway.yaml
  - ../redlight_queue/redlight_queue.yaml
seeds: [1]
