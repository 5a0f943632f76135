# Measured with svenkreiss/socialforce (the numpy version, commit ddb3d42, Helbing & Molnár
# 1995's centre-distance model) on the set-up of tests/test_crowd.cpp's HeadOn("social_force",
# 0.1): a from (1, -3.45) to (11, -3.45), b from (11, -3.55) to (1, -3.55), both from rest with
# v0 = 1.34 m/s, V0 = 2.1 m^2/s^2, sigma = 0.3 m, ellipse step 0.4 s, tau = 0.5 s, field of view
# 200 deg with weight 0.5 behind, v_max = 1.3 v0. Integrated with the simulator's delta_t =
# 0.02 s (hrisim's crowd step) and, for comparison, its default 0.4 s. Only numbers, no code.
# lateral_deviation_m: the largest |y - (-3.45)| of a while x <= 11.
headon_dt_0.02:
  lateral_deviation_m: 0.3800
  min_centre_distance_m: 0.3091
headon_dt_0.4:
  lateral_deviation_m: 0.3681
  min_centre_distance_m: 0.6499
