<?xml version="1.0"?>
<!--
  BRAVER, a point-foot biped (6 actuated joints), built from shared/braver.md.
  No official model is public: every figure below says where it comes from.
    [pub]  published: Autonomous Robots article on BRAVER (DOI 10.1007/s10514-023-10117-5)
    [ref]  a public research model of a BRAVER-like point-foot biped (not official)
    [ass]  assumed by us (no source); change only with a reason and say so here

  Frames and units: SI; every link frame has x forward, y left, z up when all joints are 0.
  The torso frame origin is the midpoint between the two abad joints (hip level).
  Joint order (tree walk, children in document order): left abad, left hip, left knee,
  right abad, right hip, right knee. The left leg comes first in this file on purpose.

  Sign conventions (all joint axes point along +x or +y of the parent-side frame):
    abad  about +x (right-hand rule, same axis on both sides): positive moves the foot to +y,
          i.e. outward for the LEFT leg and inward for the RIGHT leg.
    hip   about +y: negative swings the thigh forward (knee moves to +x).
    knee  about +y: positive is flexion (the shank swings backward relative to the thigh,
          the knee points forward). Knee limits 0.5 .. 2.3 rad, so the knee is always flexed.
  At zero angles each leg hangs straight down: thigh and shank along -z.
  Nominal stance hip -0.7 rad, knee +1.3 rad [ref]: thigh direction (sin 0.7, 0, -cos 0.7),
  shank direction (-sin 0.6, 0, -cos 0.6); the foot sphere centre lies
  x = 0.22 sin 0.7 - 0.232 sin 0.6 = +0.011 m ahead of and
  z = -(0.22 cos 0.7 + 0.232 cos 0.6) = -0.360 m below the hip-pitch axis, so the hip height
  above flat ground is 0.360 + 0.022 (foot radius) = 0.382 m, as braver.md says.

  Masses: torso 4.394 [ass, so that the total is 8.6 pub] + 2 x (0.84142 + 1.0967 + 0.154
  + 0.0104) [ref] = 8.59904 kg.
  Limits [ref]: 40 N m and 30 rad/s on every joint; abad +/-0.4, hip +/-1.3, knee 0.5..2.3 rad.
  Inertias of the leg links are the [ref] principal moments, taken as diagonal in the link
  frame [ass: principal axes aligned with the link frame].
-->
<robot name="braver">

  <!-- Torso: inertia and CoM [ref]; mass [ass] (total 8.6 kg [pub]).
       Shape [ass]: a 0.20 x 0.14 x 0.13 m box from z = 0 to z = 0.13 (visual only). The plant's
       props use it (plants/plant_config.h): the cart's rope is tied at the back face
       (-0.10, 0, 0.0635), the box sits on the top face (its centre at z = 0.19).
       No collision geometry: only the feet touch the ground in this model. -->
  <link name="torso">
    <inertial>
      <origin xyz="0.0327 0.0021 0.0635" rpy="0 0 0"/>
      <mass value="4.394"/>
      <inertia ixx="0.04388" ixy="0.00028" ixz="0.00564" iyy="0.05802" iyz="0.00101" izz="0.04926"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.065" rpy="0 0 0"/>
      <geometry><box size="0.20 0.14 0.13"/></geometry>
    </visual>
  </link>

  <!-- ===================== left leg ===================== -->
  <!-- Abad joint 0.06 m to the left of the torso origin [ref]. -->
  <joint name="left_abad_joint" type="revolute">
    <parent link="torso"/>
    <child link="left_abad"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="40" velocity="30"/>
  </joint>
  <!-- Abad link: mass and principal inertia [ref]; CoM halfway between the abad and hip-pitch
       joints [ass]. -->
  <link name="left_abad">
    <inertial>
      <origin xyz="0 0.04375 0" rpy="0 0 0"/>
      <mass value="0.84142"/>
      <inertia ixx="4.41e-4" ixy="0" ixz="0" iyy="7.48e-4" iyz="0" izz="4.02e-4"/>
    </inertial>
  </link>

  <!-- Hip-pitch joint a further 0.0875 m outward [ref]. -->
  <joint name="left_hip_joint" type="revolute">
    <parent link="left_abad"/>
    <child link="left_thigh"/>
    <origin xyz="0 0.0875 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="40" velocity="30"/>
  </joint>
  <!-- Thigh 0.22 m long [ref]; mass and inertia [ref]; CoM 0.05 m below the hip axis on the
       thigh line [ass: the knee actuator sits near the hip]. -->
  <link name="left_thigh">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="1.0967"/>
      <inertia ixx="2.15e-3" ixy="0" ixz="0" iyy="2.61e-3" iyz="0" izz="5.26e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.22"/></geometry>
    </visual>
  </link>

  <!-- Knee at the thigh end [ref]; positive = flexion (see header). -->
  <joint name="left_knee_joint" type="revolute">
    <parent link="left_thigh"/>
    <child link="left_shank"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.5" upper="2.3" effort="40" velocity="30"/>
  </joint>
  <!-- Shank 0.232 m from knee to the foot-sphere centre [ref]; mass and inertia [ref]; CoM at
       mid-shank [ass]. -->
  <link name="left_shank">
    <inertial>
      <origin xyz="0 0 -0.116" rpy="0 0 0"/>
      <mass value="0.154"/>
      <inertia ixx="1.08e-3" ixy="0" ixz="0" iyy="1.10e-3" iyz="0" izz="3.29e-5"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.116" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.232"/></geometry>
    </visual>
  </link>

  <!-- Point foot: a sphere of radius 0.022 m and mass 0.0104 kg [ref] centred at the shank end.
       Its inertia is that of a solid sphere, 2/5 m r^2 = 2.01344e-6 kg m^2 [ass]. -->
  <joint name="left_foot_joint" type="fixed">
    <parent link="left_shank"/>
    <child link="left_foot"/>
    <origin xyz="0 0 -0.232" rpy="0 0 0"/>
  </joint>
  <link name="left_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0104"/>
      <inertia ixx="2.01344e-6" ixy="0" ixz="0" iyy="2.01344e-6" iyz="0" izz="2.01344e-6"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
    </collision>
  </link>

  <!-- ===================== right leg (mirror of the left in y) ===================== -->
  <joint name="right_abad_joint" type="revolute">
    <parent link="torso"/>
    <child link="right_abad"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="40" velocity="30"/>
  </joint>
  <link name="right_abad">
    <inertial>
      <origin xyz="0 -0.04375 0" rpy="0 0 0"/>
      <mass value="0.84142"/>
      <inertia ixx="4.41e-4" ixy="0" ixz="0" iyy="7.48e-4" iyz="0" izz="4.02e-4"/>
    </inertial>
  </link>

  <joint name="right_hip_joint" type="revolute">
    <parent link="right_abad"/>
    <child link="right_thigh"/>
    <origin xyz="0 -0.0875 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3" upper="1.3" effort="40" velocity="30"/>
  </joint>
  <link name="right_thigh">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="1.0967"/>
      <inertia ixx="2.15e-3" ixy="0" ixz="0" iyy="2.61e-3" iyz="0" izz="5.26e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.22"/></geometry>
    </visual>
  </link>

  <joint name="right_knee_joint" type="revolute">
    <parent link="right_thigh"/>
    <child link="right_shank"/>
    <origin xyz="0 0 -0.22" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.5" upper="2.3" effort="40" velocity="30"/>
  </joint>
  <link name="right_shank">
    <inertial>
      <origin xyz="0 0 -0.116" rpy="0 0 0"/>
      <mass value="0.154"/>
      <inertia ixx="1.08e-3" ixy="0" ixz="0" iyy="1.10e-3" iyz="0" izz="3.29e-5"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.116" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.232"/></geometry>
    </visual>
  </link>

  <joint name="right_foot_joint" type="fixed">
    <parent link="right_shank"/>
    <child link="right_foot"/>
    <origin xyz="0 0 -0.232" rpy="0 0 0"/>
  </joint>
  <link name="right_foot">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.0104"/>
      <inertia ixx="2.01344e-6" ixy="0" ixz="0" iyy="2.01344e-6" iyz="0" izz="2.01344e-6"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.022"/></geometry>
    </collision>
  </link>

</robot>
