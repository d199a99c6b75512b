random: {seed: 1, count: 5, keys: {gait.speed_mps: {uniform: [1, 1.4]}, controller.type: {choice: [pd, smc]}}}
