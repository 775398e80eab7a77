name: highway
network: highway/highway.net.xml
routes: [highway/vehicles.trips.xml]
step_length_s: 0.1
duration_s: 30
seed: 3
ego:
  route: [A0B0]
  depart_s: 30
  type: DEFAULT_VEHTYPE
