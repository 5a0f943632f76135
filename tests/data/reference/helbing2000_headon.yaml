# Measured with a numpy integration of Helbing, Farkas & Vicsek (2000), Nature 407, 487, Eqs.
# 1-3, written from the paper outside hrisim, on the set-up of tests/test_crowd.cpp's
# HeadOn("social_force", 0.1): a from (1, -3.45) to (11, -3.45), b from (11, -3.55) to
# (1, -3.55), both from rest with v0 = 1.34 m/s, tau = 0.5 s, A = 2000 N, B = 0.08 m,
# k = 1.2e5 kg/s^2, kappa = 2.4e5 kg/(m s), m = 80 kg, radii 0.25 m, desired speed
# min(v0, d / tau) towards the goal, v_max = 1.3 v0, semi-implicit Euler at the step given.
# standing: b stands at (6, -3.55). Only numbers, no code.
# lateral_deviation_m: the largest |y - (-3.45)| of a while x <= 11.
headon_dt_0.02:
  lateral_deviation_m: 0.4330
  min_centre_distance_m: 0.5080
headon_dt_0.001:
  lateral_deviation_m: 0.4274
  min_centre_distance_m: 0.5062
standing_dt_0.02:
  lateral_deviation_m: 0.8422
  min_centre_distance_m: 0.5571
