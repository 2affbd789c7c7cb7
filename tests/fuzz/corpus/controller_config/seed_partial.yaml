period_s: 0.004
gait: {cycle_s: 0.5, duty: 0.6}
