# busy_road: 1500 m straight, 2 lanes each way at 27.78 m/s, dense traffic.
name: busy_road-1-002
network: busy_road-1-002.net.xml
routes: [vehicles.trips.xml]
duration_s: 30
seed: 1002
ego:
  route: [A0B0]
  depart_s: 30
checks:
  mean_speed_ratio: {min: 0.5}
  collisions: {max: 0}
