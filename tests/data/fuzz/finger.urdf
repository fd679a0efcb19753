<?xml version="1.0"?>
<robot name="fuzz finger" version="1.0">
  <link name="base"><visual><geometry><box size="0.04 0.02 0.08"/></geometry></visual></link>
  <link name="proximal">
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><cylinder radius="0.009" length="0.04"/></geometry></collision>
  </link>
  <link name="middle"><collision name="m"><origin xyz="0 0 0.0125"/><geometry><capsule radius="0.008" length="0.025"/></geometry></collision></link>
  <link name="distal">
    <collision><origin xyz="0 0 0.01"/><geometry><box size="0.016 0.016 0.02"/></geometry></collision>
    <visual><geometry><mesh filename="box.obj" scale="0.01 0.01 0.01"/></geometry></visual>
  </link>
  <link name="tip"><collision><geometry><sphere radius="0.005"/></geometry></collision></link>
  <joint name="mcp" type="revolute"><parent link="base"/><child link="proximal"/>
    <origin xyz="0 0.01 0.05" rpy="0.1 -0.2 0.3"/><axis xyz="1 0 0"/><limit lower="-0.3" upper="1.6" effort="2.0" velocity="1"/></joint>
  <joint name="pip" type="revolute"><parent link="proximal"/><child link="middle"/>
    <origin xyz="0 0 0.04"/><axis xyz="1 0 0"/><limit lower="0" upper="1.6" effort="1.0" velocity="1"/></joint>
  <joint name="dip" type="revolute"><parent link="middle"/><child link="distal"/>
    <origin xyz="0 0 0.025"/><axis xyz="1 0 0"/><limit lower="0" upper="1.6" effort="1.0" velocity="1"/>
    <mimic joint="pip" multiplier="0.8" offset="0"/></joint>
  <joint name="tip_slide" type="prismatic"><parent link="distal"/><child link="tip"/>
    <origin xyz="0 0 0.02"/><axis xyz="0 0 1"/><limit lower="-0.005" upper="0.005" effort="3" velocity="1"/></joint>
</robot>
