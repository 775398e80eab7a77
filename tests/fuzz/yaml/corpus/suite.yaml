name: smoke
scenarios:
  - redlight_queue/redlight_queue.yaml
  - highway/*.yaml
seeds: [1, 2, 7]
duration_s: 5
