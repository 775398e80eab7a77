name: [x]
network: {a: 1}
duration_s: abc
seed: -1
ego: [1, 2]
