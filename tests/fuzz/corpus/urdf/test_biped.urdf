<?xml version="1.0"?>
<!--
  A made-up biped for tests: NOT BRAVER. It exists to prove that nothing in plants/ depends on
  BRAVER's names, masses, lengths or axis signs. Differences from braver.urdf on purpose:
  - other link and joint names; a massive fixed "imu" link and a massless fixed "marker" link
    on the torso (merged into the torso by the builders);
  - other masses and lengths; products of inertia on the leg links;
  - joint origins with rpy rotations (the abad axes are tilted 0.1 rad in pitch);
  - the knee axis is -y, so knee flexion is NEGATIVE in this model;
  - the foot sphere (radius 0.03 m) sits on the shank link itself, offset from its origin,
    and the shank link is a leaf (no separate foot link).
  Units SI; frames x forward, y left, z up at zero angles.
-->
<robot name="test_biped">

  <link name="pelvis">
    <inertial>
      <origin xyz="-0.01 0.004 0.08" rpy="0 0 0"/>
      <mass value="11.5"/>
      <inertia ixx="0.11" ixy="-0.002" ixz="0.008" iyy="0.09" iyz="0.001" izz="0.07"/>
    </inertial>
  </link>

  <joint name="imu_mount" type="fixed">
    <parent link="pelvis"/>
    <child link="imu"/>
    <origin xyz="0.05 0.0 0.12" rpy="0.1 -0.2 0.3"/>
  </joint>
  <link name="imu">
    <inertial>
      <origin xyz="0.01 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="2e-4" ixy="0" ixz="0" iyy="3e-4" iyz="0" izz="4e-4"/>
    </inertial>
  </link>

  <joint name="marker_mount" type="fixed">
    <parent link="pelvis"/>
    <child link="marker"/>
    <origin xyz="-0.1 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="marker"/>

  <!-- left leg -->
  <joint name="l_roll" type="revolute">
    <parent link="pelvis"/>
    <child link="l_yoke"/>
    <origin xyz="0.02 0.09 -0.01" rpy="0 0.1 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="80" velocity="20"/>
  </joint>
  <link name="l_yoke">
    <inertial>
      <origin xyz="0.01 0.03 0" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="9e-4" ixy="1e-5" ixz="0" iyy="1.2e-3" iyz="-2e-5" izz="8e-4"/>
    </inertial>
  </link>

  <joint name="l_pitch" type="revolute">
    <parent link="l_yoke"/>
    <child link="l_femur"/>
    <origin xyz="0 0.05 0" rpy="0 -0.1 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="80" velocity="20"/>
  </joint>
  <link name="l_femur">
    <inertial>
      <origin xyz="0.005 0.01 -0.12" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="6e-3" ixy="2e-5" ixz="1e-4" iyy="6.5e-3" iyz="0" izz="1.1e-3"/>
    </inertial>
  </link>

  <joint name="l_knee" type="revolute">
    <parent link="l_femur"/>
    <child link="l_tibia"/>
    <origin xyz="0 0 -0.30" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.4" upper="-0.3" effort="120" velocity="15"/>
  </joint>
  <link name="l_tibia">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="3.5e-3" ixy="0" ixz="1e-5" iyy="3.6e-3" iyz="0" izz="1.0e-4"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.31" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

  <!-- right leg -->
  <joint name="r_roll" type="revolute">
    <parent link="pelvis"/>
    <child link="r_yoke"/>
    <origin xyz="0.02 -0.09 -0.01" rpy="0 0.1 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="80" velocity="20"/>
  </joint>
  <link name="r_yoke">
    <inertial>
      <origin xyz="0.01 -0.03 0" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="9e-4" ixy="-1e-5" ixz="0" iyy="1.2e-3" iyz="2e-5" izz="8e-4"/>
    </inertial>
  </link>

  <joint name="r_pitch" type="revolute">
    <parent link="r_yoke"/>
    <child link="r_femur"/>
    <origin xyz="0 -0.05 0" rpy="0 -0.1 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="80" velocity="20"/>
  </joint>
  <link name="r_femur">
    <inertial>
      <origin xyz="0.005 -0.01 -0.12" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="6e-3" ixy="-2e-5" ixz="1e-4" iyy="6.5e-3" iyz="0" izz="1.1e-3"/>
    </inertial>
  </link>

  <joint name="r_knee" type="revolute">
    <parent link="r_femur"/>
    <child link="r_tibia"/>
    <origin xyz="0 0 -0.30" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.4" upper="-0.3" effort="120" velocity="15"/>
  </joint>
  <link name="r_tibia">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="3.5e-3" ixy="0" ixz="1e-5" iyy="3.6e-3" iyz="0" izz="1.0e-4"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.31" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>

</robot>
