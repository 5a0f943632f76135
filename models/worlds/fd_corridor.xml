<!-- Fundamental-diagram corridor (docs/human-validation.md#fundamental-diagram-and-lanes): a straight corridor along x, inner width 4 m (y in [-2, 2]), 60 m long (x in [0, 60]), walls 1 m high, both ends open onto 10 m of floor. scripts/fundamental-diagram.py fills part of it with people at a given density and measures speed and lanes in a central area. -->
<mujoco model="fd_corridor">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="implicit"><flag multiccd="enable"/></option>
  <size njmax="2000" nconmax="1000" nstack="2000000"/>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="0"/></visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.82 0.82 0.80" rgb2="0.70 0.70 0.68" width="64" height="64"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="1 1" texuniform="true"/>
    <material name="wall_mat" rgba="0.85 0.83 0.78 1"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" castshadow="false" pos="30 0 8" dir="0 0 -1" diffuse="0.7 0.7 0.7" ambient="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" pos="30 0 0" size="40 4 0.1" material="floor_mat" friction="1 0.005 0.0001"/>
    <!-- walls: inner faces at y=-2 and y=2, 0.1 m thick, x in [0, 60]; both ends open -->
    <geom name="wall_south" type="box" pos="30 -2.05 0.5" size="30 0.05 0.5" material="wall_mat"/>
    <geom name="wall_north" type="box" pos="30 2.05 0.5" size="30 0.05 0.5" material="wall_mat"/>
    <site name="west_end" pos="-6 0 0" size="0.05" group="3" rgba="0.9 0.5 0.1 0.6"/>
    <site name="east_end" pos="66 0 0" size="0.05" group="3" rgba="0.9 0.5 0.1 0.6"/>
  </worldbody>
</mujoco>
