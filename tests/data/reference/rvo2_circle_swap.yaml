# Measured with RVO2 (snape/RVO2, van den Berg et al.'s reference library) compiled in double
# and dividing as hrisim does (a quotient x / s, not x · (1 / s); RVO_EPSILON 1e-9 as hrisim's),
# on tests/test_crowd_scale.cpp's circle swap: 16 agents at angle 2πk/16 + 0.1 sin(12.9898 k),
# radius 4 + 0.2 cos(7.3 k) m around the origin, each walking to the antipode; preferred
# velocity d/|d| · min(1.34, |d| / 0.5 s) towards the goal until within 0.3 m, then 0; max
# speed 1.3 · 1.34 m/s, neighbour distance 10 m, 10 neighbours, time horizon 5 s, radius
# 0.25 m, time step 0.02 s, from rest. Positions after 300 steps (6 s), x_m y_m per agent in
# order, printed with 17 significant digits. Only numbers, no code.
steps: 300
positions_m:
  - [0.30230838441127023, -1.5628213275454164]
  - [0.65778693661455168, -1.1531461653745034]
  - [0.43740643165636334, 0.4435718229683448]
  - [-0.7789046336257367, 0.73422801729437404]
  - [-0.75529395769601204, -1.2814029239837992]
  - [-0.55615335666889198, 0.28386340608132465]
  - [-0.0059335181871569172, -0.36363046773642349]
  - [-1.0980154002820133, -0.82333453025141057]
  - [0.58496588399360061, -0.45116298437890617]
  - [3.3221665479074609, 1.1432291606846046]
  - [1.77719513144043, 1.014893634729003]
  - [0.79902123595661911, 0.094722431946006908]
  - [-0.14756898386754261, -1.3002746446502009]
  - [-0.4354754514131608, -0.78424442863856758]
  - [-0.06908013406309392, 0.43595876620738666]
  - [-0.31163044218303487, 0.98110293299710416]
