# red_stop: a signalized junction, 200 m approaches, 2 lane(s) each way at 13.89 m/s;
# the west approach is red for the first 45 s of SUMO time, then green for 30 s.
name: red_stop-1-000
network: red_stop-1-000.net.xml
routes: [vehicles.trips.xml, pedestrians.trips.xml]
additional: [signals.add.xml]
duration_s: 30
seed: 1000
ego:
  from: left0A0
  to: A0right0
  depart_s: 5
checks:
  red_light: {max: 0}
  progress: {min: 100}
