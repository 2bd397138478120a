<?xml version="1.0" encoding="utf-8"?>
<!--
  pact_icub: simplified iCub-class humanoid for the "pact" project (code generator and ODE simulation).
  23 actuated revolute joints (torso 3, arms 2x4, legs 2x6); neck, head, wrists and hands are rigid (fixed joints).

  Figures (link masses, centres of mass, joint positions, position limits) are rounded from the iCub model
  "iCubGenova04" of robotology/icub-models (iCub/robots/iCubGenova04/model.urdf, commit dca8c618;
  copyright Istituto Italiano di Tecnologia, licensed CC BY-SA 4.0). Positions are rounded to 1 mm and
  masses to 1 g, left/right averaged so the model is mirror-symmetric. This is a new, simplified model
  (own structure, primitive geometry), not a copy of that file. Documentation: docs/model.md.

  Conventions:
   - root_link (pelvis, URDF root) follows REP-103: x forward, y left, z up; origin on the torso pitch axis.
     (The iCub root_link is rotated by pi about z: x backward, y right.)
   - At zero joint positions the robot stands straight, legs vertical, arms hanging along the body.
   - Every link frame is parallel to root_link at zero configuration (all joint origins have rpy 0),
     except the contact frames l/r_upper_leg_contact (see below).
   - Every joint axis is a unit coordinate axis; its sign is the iCub axis rotated into this root frame and
     rounded to the nearest axis, so iCub joint values mean the same posture here (e.g. hip_pitch > 0 moves
     the thigh forward, knee < 0 flexes the knee, shoulder_pitch < 0 raises the arm forward, elbow > 0 flexes).
   - Inertias are those of the solid collision primitive of each link with the link mass, about the CoM,
     axes parallel to the link frame. Units: SI (m, kg, rad, N m, rad/s).
   - Frames: imu_frame (head), l/r_sole (foot sole, z up, x forward), l/r_upper_leg_contact (back of the thigh,
     z = contact normal into the thigh, i.e. forward at zero config; x down), l/r_hand_contact (palm centre,
     parallel to the hand frame).
-->
<robot name="pact_icub">
  <material name="grey"><color rgba="0.7 0.7 0.7 1"/></material>
  <material name="dark"><color rgba="0.3 0.3 0.35 1"/></material>

  <!-- ===== pelvis (URDF root) ===== -->
  <link name="root_link">
    <inertial>
      <origin xyz="-0.025 0 -0.044" rpy="0 0 0"/>
      <mass value="5.091"/>
      <inertia ixx="1.2558e-02" ixy="0" ixz="0" iyy="7.6789e-03" iyz="0" izz="1.1752e-02"/>
    </inertial>
    <visual>
      <origin xyz="-0.025 0 -0.044" rpy="0 0 0"/>
      <geometry><box size="0.09 0.14 0.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.025 0 -0.044" rpy="0 0 0"/>
      <geometry><box size="0.09 0.14 0.1"/></geometry>
    </collision>
  </link>

  <!-- ===== torso ===== -->
  <link name="torso_1">
    <inertial>
      <origin xyz="0 0 0.029" rpy="0 0 0"/>
      <mass value="0.671"/>
      <inertia ixx="3.0614e-04" ixy="0" ixz="0" iyy="2.0969e-04" iyz="0" izz="3.0614e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.029" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.029" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.025" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="root_link"/>
    <child link="torso_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3491" upper="1.2217" effort="60" velocity="5.0"/>
  </joint>
  <link name="torso_2">
    <inertial>
      <origin xyz="0 0 0.036" rpy="0 0 0"/>
      <mass value="0.426"/>
      <inertia ixx="1.3312e-04" ixy="0" ixz="0" iyy="1.9436e-04" iyz="0" izz="1.9436e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.036" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.06"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.036" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="torso_roll" type="revolute">
    <origin xyz="0 0 0.032" rpy="0 0 0"/>
    <parent link="torso_1"/>
    <child link="torso_2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.5236" upper="0.5236" effort="60" velocity="5.0"/>
  </joint>
  <link name="chest">
    <inertial>
      <origin xyz="-0.047 0 0.073" rpy="0 0 0"/>
      <mass value="7.638"/>
      <inertia ixx="3.3098e-02" ixy="0" ixz="0" iyy="2.9788e-02" iyz="0" izz="2.1641e-02"/>
    </inertial>
    <visual>
      <origin xyz="-0.047 0 0.073" rpy="0 0 0"/>
      <geometry><box size="0.12 0.14 0.18"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.047 0 0.073" rpy="0 0 0"/>
      <geometry><box size="0.12 0.14 0.18"/></geometry>
    </collision>
  </link>
  <joint name="torso_yaw" type="revolute">
    <origin xyz="0.005 0 0.05" rpy="0 0 0"/>
    <parent link="torso_2"/>
    <child link="chest"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.8727" upper="0.8727" effort="60" velocity="5.0"/>
  </joint>
  <link name="neck">
    <inertial>
      <origin xyz="-0.002 0 0.029" rpy="0 0 0"/>
      <mass value="0.303"/>
      <inertia ixx="7.0700e-05" ixy="0" ixz="0" iyy="7.0700e-05" iyz="0" izz="6.0600e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.002 0 0.029" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.002 0 0.029" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="neck_fixed_joint" type="fixed">
    <origin xyz="0.006 0 0.173" rpy="0 0 0"/>
    <parent link="chest"/>
    <child link="neck"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="-0.008 0 0.091" rpy="0 0 0"/>
      <mass value="1.507"/>
      <inertia ixx="2.9537e-03" ixy="0" ixz="0" iyy="2.9537e-03" iyz="0" izz="2.9537e-03"/>
    </inertial>
    <visual>
      <origin xyz="-0.008 0 0.091" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.008 0 0.091" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
  <joint name="head_fixed_joint" type="fixed">
    <origin xyz="0 0 0.009" rpy="0 0 0"/>
    <parent link="neck"/>
    <child link="head"/>
  </joint>
  <link name="imu_frame"/>
  <joint name="imu_fixed_joint" type="fixed">
    <origin xyz="0.009 0.01 0.111" rpy="0 0 0"/>
    <parent link="head"/>
    <child link="imu_frame"/>
  </joint>

  <!-- ===== left arm ===== -->
  <link name="l_shoulder_1">
    <inertial>
      <origin xyz="-0.006 0.002 0" rpy="0 0 0"/>
      <mass value="0.115"/>
      <inertia ixx="1.8400e-05" ixy="0" ixz="0" iyy="1.8400e-05" iyz="0" izz="1.8400e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.006 0.002 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.006 0.002 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <origin xyz="0.006 0.109 0.093" rpy="0 0 0"/>
    <parent link="chest"/>
    <child link="l_shoulder_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6668" upper="0.1745" effort="40" velocity="6.0"/>
  </joint>
  <link name="l_shoulder_2">
    <inertial>
      <origin xyz="-0.012 0.004 -0.016" rpy="0 0 0"/>
      <mass value="0.238"/>
      <inertia ixx="5.9500e-05" ixy="0" ixz="0" iyy="5.9500e-05" iyz="0" izz="5.9500e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.012 0.004 -0.016" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.012 0.004 -0.016" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_shoulder_1"/>
    <child link="l_shoulder_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0000" upper="2.8065" effort="40" velocity="6.0"/>
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0.008 0 -0.091" rpy="0 0 0"/>
      <mass value="1.105"/>
      <inertia ixx="1.5746e-03" ixy="0" ixz="0" iyy="1.5746e-03" iyz="0" izz="4.9725e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.008 0 -0.091" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.008 0 -0.091" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_shoulder_2"/>
    <child link="l_upper_arm"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.6458" upper="1.3963" effort="30" velocity="6.0"/>
  </joint>
  <link name="l_forearm">
    <inertial>
      <origin xyz="-0.017 -0.001 -0.055" rpy="0 0 0"/>
      <mass value="0.903"/>
      <inertia ixx="1.6160e-03" ixy="0" ixz="0" iyy="1.6160e-03" iyz="0" izz="2.8219e-04"/>
    </inertial>
    <visual>
      <origin xyz="-0.017 -0.001 -0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.14"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.017 -0.001 -0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0.015 0 -0.159" rpy="0 0 0"/>
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.2618" upper="1.8500" effort="30" velocity="6.0"/>
  </joint>
  <link name="l_hand">
    <inertial>
      <origin xyz="0.004 -0.012 -0.059" rpy="0 0 0"/>
      <mass value="0.284"/>
      <inertia ixx="3.5680e-04" ixy="0" ixz="0" iyy="3.9997e-04" iyz="0" izz="7.5165e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.004 -0.012 -0.059" rpy="0 0 0"/>
      <geometry><box size="0.05 0.026 0.12"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.004 -0.012 -0.059" rpy="0 0 0"/>
      <geometry><box size="0.05 0.026 0.12"/></geometry>
    </collision>
  </link>
  <joint name="l_wrist_fixed_joint" type="fixed">
    <origin xyz="-0.015 0 -0.143" rpy="0 0 0"/>
    <parent link="l_forearm"/>
    <child link="l_hand"/>
  </joint>
  <link name="l_hand_contact"/>
  <joint name="l_hand_contact_fixed_joint" type="fixed">
    <origin xyz="-0.002 -0.025 -0.059" rpy="0 0 0"/>
    <parent link="l_hand"/>
    <child link="l_hand_contact"/>
  </joint>

  <!-- ===== right arm ===== -->
  <link name="r_shoulder_1">
    <inertial>
      <origin xyz="-0.006 -0.002 0" rpy="0 0 0"/>
      <mass value="0.115"/>
      <inertia ixx="1.8400e-05" ixy="0" ixz="0" iyy="1.8400e-05" iyz="0" izz="1.8400e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.006 -0.002 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.006 -0.002 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="0.006 -0.109 0.093" rpy="0 0 0"/>
    <parent link="chest"/>
    <child link="r_shoulder_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6668" upper="0.1745" effort="40" velocity="6.0"/>
  </joint>
  <link name="r_shoulder_2">
    <inertial>
      <origin xyz="-0.012 -0.004 -0.016" rpy="0 0 0"/>
      <mass value="0.238"/>
      <inertia ixx="5.9500e-05" ixy="0" ixz="0" iyy="5.9500e-05" iyz="0" izz="5.9500e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.012 -0.004 -0.016" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.012 -0.004 -0.016" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_shoulder_1"/>
    <child link="r_shoulder_2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.0000" upper="2.8065" effort="40" velocity="6.0"/>
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0.008 0 -0.091" rpy="0 0 0"/>
      <mass value="1.105"/>
      <inertia ixx="1.5746e-03" ixy="0" ixz="0" iyy="1.5746e-03" iyz="0" izz="4.9725e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.008 0 -0.091" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.008 0 -0.091" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_shoulder_2"/>
    <child link="r_upper_arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6458" upper="1.3963" effort="30" velocity="6.0"/>
  </joint>
  <link name="r_forearm">
    <inertial>
      <origin xyz="-0.017 0.001 -0.055" rpy="0 0 0"/>
      <mass value="0.903"/>
      <inertia ixx="1.6160e-03" ixy="0" ixz="0" iyy="1.6160e-03" iyz="0" izz="2.8219e-04"/>
    </inertial>
    <visual>
      <origin xyz="-0.017 0.001 -0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.14"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.017 0.001 -0.055" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <origin xyz="0.015 0 -0.159" rpy="0 0 0"/>
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.2618" upper="1.8500" effort="30" velocity="6.0"/>
  </joint>
  <link name="r_hand">
    <inertial>
      <origin xyz="0.004 0.012 -0.059" rpy="0 0 0"/>
      <mass value="0.284"/>
      <inertia ixx="3.5680e-04" ixy="0" ixz="0" iyy="3.9997e-04" iyz="0" izz="7.5165e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.004 0.012 -0.059" rpy="0 0 0"/>
      <geometry><box size="0.05 0.026 0.12"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.004 0.012 -0.059" rpy="0 0 0"/>
      <geometry><box size="0.05 0.026 0.12"/></geometry>
    </collision>
  </link>
  <joint name="r_wrist_fixed_joint" type="fixed">
    <origin xyz="-0.015 0 -0.143" rpy="0 0 0"/>
    <parent link="r_forearm"/>
    <child link="r_hand"/>
  </joint>
  <link name="r_hand_contact"/>
  <joint name="r_hand_contact_fixed_joint" type="fixed">
    <origin xyz="-0.002 0.025 -0.059" rpy="0 0 0"/>
    <parent link="r_hand"/>
    <child link="r_hand_contact"/>
  </joint>

  <!-- ===== left leg ===== -->
  <link name="l_hip_1">
    <inertial>
      <origin xyz="0 -0.006 0" rpy="0 0 0"/>
      <mass value="0.920"/>
      <inertia ixx="3.9867e-04" ixy="0" ixz="0" iyy="4.1400e-04" iyz="0" izz="3.9867e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.006 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 -0.006 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="-0.007 0.07 -0.12" rpy="0 0 0"/>
    <parent link="root_link"/>
    <child link="l_hip_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.7854" upper="2.3387" effort="60" velocity="5.1"/>
  </joint>
  <link name="l_hip_2">
    <inertial>
      <origin xyz="0 0 -0.054" rpy="0 0 0"/>
      <mass value="0.541"/>
      <inertia ixx="2.3443e-04" ixy="0" ixz="0" iyy="2.3443e-04" iyz="0" izz="2.4345e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.054" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.054" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_hip_1"/>
    <child link="l_hip_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3491" upper="2.0944" effort="40" velocity="7.6"/>
  </joint>
  <link name="l_upper_leg">
    <inertial>
      <origin xyz="0.003 0 -0.079" rpy="0 0 0"/>
      <mass value="1.806"/>
      <inertia ixx="6.5618e-03" ixy="0" ixz="0" iyy="6.5618e-03" iyz="0" izz="2.2575e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.051" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.19"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.051" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.089" rpy="0 0 0"/>
    <parent link="l_hip_2"/>
    <child link="l_upper_leg"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3963" upper="1.3963" effort="40" velocity="7.6"/>
  </joint>
  <link name="l_upper_leg_contact"/>
  <joint name="l_upper_leg_contact_fixed_joint" type="fixed">
    <origin xyz="-0.05 0 -0.005" rpy="0 1.5707963267948966 0"/>
    <parent link="l_upper_leg"/>
    <child link="l_upper_leg_contact"/>
  </joint>
  <link name="l_lower_leg">
    <inertial>
      <origin xyz="0.001 0.004 -0.089" rpy="0 0 0"/>
      <mass value="1.472"/>
      <inertia ixx="3.7291e-03" ixy="0" ixz="0" iyy="3.7291e-03" iyz="0" izz="1.1776e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.089" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.16"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.089" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="l_knee" type="revolute">
    <origin xyz="0 0 -0.145" rpy="0 0 0"/>
    <parent link="l_upper_leg"/>
    <child link="l_lower_leg"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.1642" upper="0.0698" effort="60" velocity="7.6"/>
  </joint>
  <link name="l_ankle_1">
    <inertial>
      <origin xyz="0.015 0.001 0" rpy="0 0 0"/>
      <mass value="0.680"/>
      <inertia ixx="1.7000e-04" ixy="0" ixz="0" iyy="1.7000e-04" iyz="0" izz="1.7000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0.001 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.015 0.001 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.201" rpy="0 0 0"/>
    <parent link="l_lower_leg"/>
    <child link="l_ankle_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6109" upper="0.6109" effort="60" velocity="7.6"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.018 0.003 -0.051" rpy="0 0 0"/>
      <mass value="0.648"/>
      <inertia ixx="3.1320e-04" ixy="0" ixz="0" iyy="1.1070e-03" iyz="0" izz="1.3230e-03"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 -0.049" rpy="0 0 0"/>
      <geometry><box size="0.14 0.07 0.03"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.015 0 -0.049" rpy="0 0 0"/>
      <geometry><box size="0.14 0.07 0.03"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="l_ankle_1"/>
    <child link="l_foot"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4363" upper="0.4363" effort="40" velocity="7.6"/>
  </joint>
  <link name="l_sole"/>
  <joint name="l_sole_fixed_joint" type="fixed">
    <origin xyz="0 0 -0.064" rpy="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_sole"/>
  </joint>

  <!-- ===== right leg ===== -->
  <link name="r_hip_1">
    <inertial>
      <origin xyz="0 0.006 0" rpy="0 0 0"/>
      <mass value="0.920"/>
      <inertia ixx="3.9867e-04" ixy="0" ixz="0" iyy="4.1400e-04" iyz="0" izz="3.9867e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0.006 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0.006 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="-0.007 -0.07 -0.12" rpy="0 0 0"/>
    <parent link="root_link"/>
    <child link="r_hip_1"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.7854" upper="2.3387" effort="60" velocity="5.1"/>
  </joint>
  <link name="r_hip_2">
    <inertial>
      <origin xyz="0 0 -0.054" rpy="0 0 0"/>
      <mass value="0.541"/>
      <inertia ixx="2.3443e-04" ixy="0" ixz="0" iyy="2.3443e-04" iyz="0" izz="2.4345e-04"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.054" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.054" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_hip_1"/>
    <child link="r_hip_2"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.3491" upper="2.0944" effort="40" velocity="7.6"/>
  </joint>
  <link name="r_upper_leg">
    <inertial>
      <origin xyz="0.003 0 -0.079" rpy="0 0 0"/>
      <mass value="1.806"/>
      <inertia ixx="6.5618e-03" ixy="0" ixz="0" iyy="6.5618e-03" iyz="0" izz="2.2575e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.051" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.19"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.051" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.19"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.089" rpy="0 0 0"/>
    <parent link="r_hip_2"/>
    <child link="r_upper_leg"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.3963" upper="1.3963" effort="40" velocity="7.6"/>
  </joint>
  <link name="r_upper_leg_contact"/>
  <joint name="r_upper_leg_contact_fixed_joint" type="fixed">
    <origin xyz="-0.05 0 -0.005" rpy="0 1.5707963267948966 0"/>
    <parent link="r_upper_leg"/>
    <child link="r_upper_leg_contact"/>
  </joint>
  <link name="r_lower_leg">
    <inertial>
      <origin xyz="0.001 -0.004 -0.089" rpy="0 0 0"/>
      <mass value="1.472"/>
      <inertia ixx="3.7291e-03" ixy="0" ixz="0" iyy="3.7291e-03" iyz="0" izz="1.1776e-03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.089" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.16"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.089" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 0 -0.145" rpy="0 0 0"/>
    <parent link="r_upper_leg"/>
    <child link="r_lower_leg"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.1642" upper="0.0698" effort="60" velocity="7.6"/>
  </joint>
  <link name="r_ankle_1">
    <inertial>
      <origin xyz="0.015 -0.001 0" rpy="0 0 0"/>
      <mass value="0.680"/>
      <inertia ixx="1.7000e-04" ixy="0" ixz="0" iyy="1.7000e-04" iyz="0" izz="1.7000e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.015 -0.001 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.015 -0.001 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.201" rpy="0 0 0"/>
    <parent link="r_lower_leg"/>
    <child link="r_ankle_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6109" upper="0.6109" effort="60" velocity="7.6"/>
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.018 -0.003 -0.051" rpy="0 0 0"/>
      <mass value="0.648"/>
      <inertia ixx="3.1320e-04" ixy="0" ixz="0" iyy="1.1070e-03" iyz="0" izz="1.3230e-03"/>
    </inertial>
    <visual>
      <origin xyz="0.015 0 -0.049" rpy="0 0 0"/>
      <geometry><box size="0.14 0.07 0.03"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.015 0 -0.049" rpy="0 0 0"/>
      <geometry><box size="0.14 0.07 0.03"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="r_ankle_1"/>
    <child link="r_foot"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.4363" upper="0.4363" effort="40" velocity="7.6"/>
  </joint>
  <link name="r_sole"/>
  <joint name="r_sole_fixed_joint" type="fixed">
    <origin xyz="0 0 -0.064" rpy="0 0 0"/>
    <parent link="r_foot"/>
    <child link="r_sole"/>
  </joint>
</robot>
