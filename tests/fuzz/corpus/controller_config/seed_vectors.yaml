trunk:
  kp_com: [1, 2, 3]
  q1: 5
