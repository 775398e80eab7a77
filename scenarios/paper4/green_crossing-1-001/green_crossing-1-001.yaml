# green_crossing: a signalized junction, 237 m approaches, 3 lane(s) each way at 16.67 m/s;
# the west approach is red for the first 5 s of SUMO time, then green for 55 s.
name: green_crossing-1-001
network: green_crossing-1-001.net.xml
routes: [vehicles.trips.xml, pedestrians.trips.xml]
additional: [signals.add.xml]
duration_s: 35
seed: 1001
ego:
  from: left0A0
  to: A0right0
  depart_s: 6
checks:
  junction_crossed_s: {max: 32}
  red_light: {max: 0}
