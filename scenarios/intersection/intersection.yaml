# Signalized 4-way intersection, 2 lanes each way, crosswalks and pedestrians.
# Made by tools/make-scenarios.sh library.
name: intersection
network: intersection.net.xml
routes: [vehicles.trips.xml, pedestrians.trips.xml]
duration_s: 25
seed: 1
ego:
  from: left0A0
  to: A0right0
  depart_s: 40
background: reactive
