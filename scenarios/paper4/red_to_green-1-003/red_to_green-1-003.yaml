# red_to_green: a signalized junction, 181 m approaches, 2 lane(s) each way at 13.89 m/s;
# the west approach is red for the first 27 s of SUMO time, then green for 40 s.
name: red_to_green-1-003
network: red_to_green-1-003.net.xml
routes: [vehicles.trips.xml, pedestrians.trips.xml]
additional: [signals.add.xml]
duration_s: 39
seed: 1003
ego:
  from: left0A0
  to: A0right0
  depart_s: 5
checks:
  start_delay_s: {max: 3}
  red_light: {max: 0}
