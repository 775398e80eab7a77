# The ego approaches at speed a queue stopped at a red light (the west approach is red for the
# first 42 s). A policy that ignores the queue (cv) runs into it.
name: redlight_queue
network: redlight_queue.net.xml
routes: [queue.trips.xml]
duration_s: 20
seed: 1
ego:
  id: ego
background: reactive
