name: redlight_queue
network: redlight_queue/redlight_queue.net.xml
routes: [redlight_queue/queue.trips.xml]
duration_s: 20
seed: 1
ego:
  id: ego
background: reactive
