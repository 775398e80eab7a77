name: intersection
network: intersection/intersection.net.xml
routes: [intersection/vehicles.trips.xml, intersection/pedestrians.trips.xml]
duration_s: 25
seed: 1
ego:
  from: left0A0
  to: A0right0
  depart_s: 40
  depart_lane: best
  depart_speed: max
background: replay
sumo_args: [--lanechange.duration, "2"]
