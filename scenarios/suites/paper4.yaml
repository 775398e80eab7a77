# The paper's four driving-scenario prediction cases, each with its behaviour checks (made by
# `tools/make-scenarios.sh library`, i.e. `paper4 scenarios/paper4 1 4`; the checks are
# documented in scenarios/paper4/README.md):
#   red_stop        a red light: the ego must stop before the line (red_light 0)
#   green_crossing  a busy junction on green: the ego must cross it (junction_crossed_s)
#   busy_road       a straight road with dense traffic: drive on (mean_speed_ratio)
#   red_to_green    the light turns green: the ego must start promptly (start_delay_s)
name: paper4
scenarios:
  - ../paper4/*/*.yaml
seeds: [1]
