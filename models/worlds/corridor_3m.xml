<!-- Encounter corridor (issue 26's encounter suite, docs/scenario-format.md): a straight corridor along x, inner width 3 m (y in [-1.5, 1.5]), 14 m long (x in [0, 14]), closed at both ends, walls 1 m high. A B21 (0.52 m) and a person (0.5 m) pass each other with 1.98 m to spare; two people abreast and a robot fit side by side. -->
<mujoco model="corridor_3m">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="implicit"><flag multiccd="enable"/></option>
  <size njmax="300" nconmax="150" nstack="300000"/>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="0"/></visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.82 0.82 0.80" rgb2="0.70 0.70 0.68" width="64" height="64"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="1 1" texuniform="true"/>
    <material name="wall_mat" rgba="0.85 0.83 0.78 1"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" castshadow="false" pos="7 0 6" dir="0 0 -1" diffuse="0.7 0.7 0.7" ambient="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" pos="7 0 0" size="7.5 2 0.1" material="floor_mat" friction="1 0.005 0.0001"/>
    <!-- walls: inner faces at x=0, x=14, y=-1.5, y=1.5; 0.1 m thick, 1.0 m high -->
    <geom name="wall_south" type="box" pos="7 -1.55 0.5" size="7.1 0.05 0.5" material="wall_mat"/>
    <geom name="wall_north" type="box" pos="7 1.55 0.5" size="7.1 0.05 0.5" material="wall_mat"/>
    <geom name="wall_west" type="box" pos="-0.05 0 0.5" size="0.05 1.5 0.5" material="wall_mat"/>
    <geom name="wall_east" type="box" pos="14.05 0 0.5" size="0.05 1.5 0.5" material="wall_mat"/>
    <!-- locations -->
    <site name="west_end" pos="1 0 0" euler="0 0 0" size="0.05" group="3" rgba="0.1 0.4 0.9 0.6"/>
    <site name="east_end" pos="13 0 0" euler="0 0 3.1416" size="0.05" group="3" rgba="0.1 0.4 0.9 0.6"/>
    <site name="middle" pos="7 0 0" euler="0 0 0" size="0.05" group="3" rgba="0.1 0.8 0.2 0.6"/>
  </worldbody>
</mujoco>
