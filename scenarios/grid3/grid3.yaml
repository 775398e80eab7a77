# 3x3 signalized grid, 200 m blocks, 2 lanes each way, pedestrians.
name: grid3
network: grid3.net.xml
routes: [vehicles.trips.xml, pedestrians.trips.xml]
duration_s: 30
seed: 1
ego:
  from: left0A0
  to: C2top2
  depart_s: 60
background: reactive
