# 1.5 km straight road, 3 lanes each way, dense traffic.
name: highway
network: highway.net.xml
routes: [vehicles.trips.xml]
duration_s: 30
seed: 1
ego:
  route: [A0B0]
  depart_s: 30
background: reactive
