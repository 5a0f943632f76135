<!-- Planar B21: slide x, slide y and hinge yaw with velocity servos. 2.8x cheaper to step than
     the wheeled model (one robot in the lab with implicitfast: 2.3 vs 6.4 us a step, quiet
     machine; docs/architecture.md#speed). The controller commands velocity only along the
     heading, so it stays non-holonomic. Template tokens as in b21.xml. Dimensions as b21.xml
     (docs/models.md#b21). -->
<mujoco model="b21_planar">
  <worldbody>
    <body name="$NAME" pos="$X $Y 0">
      <joint name="$NAME_x" type="slide" axis="1 0 0" damping="0"/>
      <joint name="$NAME_y" type="slide" axis="0 1 0" damping="0"/>
      <joint name="$NAME_yaw" type="hinge" axis="0 0 1" ref="0"/>
      <geom name="$NAME_base" type="cylinder" size="0.26 0.15" pos="0 0 0.2" mass="60" rgba="0.75 0.2 0.15 1"/>
      <geom name="$NAME_torso" type="cylinder" size="0.2 0.3" pos="0 0 0.65" mass="20" rgba="0.8 0.8 0.8 1"/>
      <geom name="$NAME_nose" type="box" size="0.05 0.03 0.02" pos="0.2 0 0.97" contype="0" conaffinity="0" mass="0" rgba="0.1 0.1 0.1 1"/>
    </body>
  </worldbody>
  <actuator>
    <velocity name="$NAME_x" joint="$NAME_x" kv="4000" forcelimited="true" forcerange="-2000 2000"/>
    <velocity name="$NAME_y" joint="$NAME_y" kv="4000" forcelimited="true" forcerange="-2000 2000"/>
    <velocity name="$NAME_yaw" joint="$NAME_yaw" kv="1000" forcelimited="true" forcerange="-1000 1000"/>
  </actuator>
</mujoco>
