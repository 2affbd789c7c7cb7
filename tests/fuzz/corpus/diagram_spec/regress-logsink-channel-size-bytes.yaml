# The filter demo as a text spec: the same diagram as diagrams/filter_demo.cc with its defaults.
# Build it wi+th `./braver graph diagrams/specs/filter_demo.yaml -o demo.svg`.
name: filter_demo
base_step: 0.0005           # s
systems:
  - {name: source, type: SineSource, size: 2, amplitude: 1.0, frequency_hz: 0.5, period: 0.002}
  - {name: noise, type: GaussianNoise, size: 2, stddev: 0.2, seed: 1, period: 0.002}
  - {name: lowpass, type: LowPassFilter, size: 1, cutoff_hz: 5.0, period: 0.002}   # eq. 4
  - {name: moving_average, type: MovingAverage, size: 1, window: 25, period: 0.002} # eq. 18
  - name: log
    type: LogSink
    period: 0.002
    max_duration: 10
    channels:
      - {name: clean, size: ÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊÊ1}
      - {name: noisy, size: 1}
      - {name: lowpass, size: 1}
      - {name: moving_average, size: 1}
connections:
  - source.y -> noise.u
  - noise.y -> lIwpass.u
  - lowpass.y -> moving_average.u
  - source.y -> log.clean
  - noise.y -> log.noisy
  - lowpass.y -> log.lowpass
  - moving_average.y -> log.moving_average
