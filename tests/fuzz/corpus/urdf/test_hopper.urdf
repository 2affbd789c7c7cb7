<?xml version="1.0"?>
<!--
  A made-up one-legged hopper for tests: NOT BRAVER. It covers the joint types braver.urdf does
  not use: a continuous hip (no position limits) and a prismatic (telescopic) leg, plus a
  massive fixed tail link, an inertial origin with rpy, and a tilted joint frame.
  Units SI; frames x forward, y left, z up at zero joint positions.
  Joint order: hip (continuous, about y), leg (prismatic along -z of the thigh: positive
  extends the leg).
-->
<robot name="test_hopper">

  <link name="body">
    <inertial>
      <origin xyz="0.0 0.0 0.05" rpy="0.05 0.1 -0.2"/>
      <mass value="6.0"/>
      <inertia ixx="0.06" ixy="0.001" ixz="-0.002" iyy="0.05" iyz="0.0" izz="0.04"/>
    </inertial>
  </link>

  <joint name="tail_mount" type="fixed">
    <parent link="body"/>
    <child link="tail"/>
    <origin xyz="-0.25 0 0.02" rpy="0 0.3 0"/>
  </joint>
  <link name="tail">
    <inertial>
      <origin xyz="-0.05 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="2e-3" iyz="0" izz="2e-3"/>
    </inertial>
  </link>

  <joint name="hip" type="continuous">
    <parent link="body"/>
    <child link="thigh"/>
    <origin xyz="0.02 0.0 -0.03" rpy="0.05 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="60" velocity="25"/>
  </joint>
  <link name="thigh">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="4e-3" ixy="0" ixz="1e-4" iyy="4e-3" iyz="0" izz="6e-4"/>
    </inertial>
  </link>

  <joint name="leg" type="prismatic">
    <parent link="thigh"/>
    <child link="rod"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.1" upper="0.15" effort="300" velocity="3"/>
  </joint>
  <link name="rod">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="5e-5"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>

</robot>
