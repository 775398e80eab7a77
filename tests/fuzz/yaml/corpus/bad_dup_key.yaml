name: a
name: b
network: redlight_queue/redlight_queue.net.xml
ego: {id: ego}
