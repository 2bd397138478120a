<?xml version="1.0"?>
<!-- A test robot of pact's own making (tests/codegen): 32 actuated joints, more than iCub; a world root fixed to the floating base; point masses; a locked thumb, the other held at 0; continuous wrists; mesh-only links not asked to collide. -->
<robot name="humanoid32">
  <!-- A world root, joined to the floating base by a fixed joint; dropped. -->
  <link name="world">
  </link>
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.046875" ixy="0" ixz="0" iyy="0.0260417" iyz="0" izz="0.0541667"/>
    </inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.2 0.3 0.15"/></geometry></collision>
  </link>
  <joint name="world_to_pelvis" type="fixed">
    <origin xyz="0 0 1" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="pelvis"/>
  </joint>
  <link name="torso_1">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000208333" ixy="0" ixz="0" iyy="0.000208333" iyz="0" izz="0.000208333"/>
    </inertial>
  </link>
  <joint name="torso_yaw" type="revolute">
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="torso_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="100" velocity="8"/>
  </joint>
  <link name="torso_2">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000208333" ixy="0" ixz="0" iyy="0.000208333" iyz="0" izz="0.000208333"/>
    </inertial>
  </link>
  <joint name="torso_roll" type="revolute">
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <parent link="torso_1"/>
    <child link="torso_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="100" velocity="8"/>
  </joint>
  <link name="chest">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.141667" ixy="0" ixz="0" iyy="0.108333" iyz="0" izz="0.0866667"/>
    </inertial>
    <collision><origin xyz="0 0 0.17" rpy="0 0 0"/><geometry><box size="0.2 0.3 0.35"/></geometry></collision>
  </link>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <parent link="torso_2"/>
    <child link="chest"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4" upper="1.3" effort="100" velocity="8"/>
  </joint>
  <link name="neck_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.5e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="neck_yaw" type="revolute">
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <parent link="chest"/>
    <child link="neck_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7" upper="0.7" effort="10" velocity="8"/>
  </joint>
  <link name="neck_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.5e-05" ixy="0" ixz="0" iyy="1.5e-05" iyz="0" izz="1.5e-05"/>
    </inertial>
  </link>
  <joint name="neck_pitch" type="revolute">
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <parent link="neck_1"/>
    <child link="neck_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7" upper="0.7" effort="10" velocity="8"/>
  </joint>
  <!-- Mesh-only; not asked to collide. -->
  <link name="head">
    <inertial>
      <origin xyz="0.03 0 0.08" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0082" ixy="0" ixz="0" iyy="0.00905" iyz="0" izz="0.00725"/>
    </inertial>
    <visual><geometry><mesh filename="package://pact_test/head.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://pact_test/head.stl"/></geometry></collision>
  </link>
  <joint name="neck_roll" type="revolute">
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <parent link="neck_2"/>
    <child link="head"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.7" effort="10" velocity="8"/>
  </joint>
  <!-- Point mass. -->
  <link name="head_imu">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="head_imu_joint" type="fixed">
    <origin xyz="0.05 0 0.1" rpy="0 0 0"/>
    <parent link="head"/>
    <child link="head_imu"/>
  </joint>
  <link name="l_shoulder_1">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/>
    </inertial>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <origin xyz="0 0.22 0.32" rpy="0.2 0 0"/>
    <parent link="chest"/>
    <child link="l_shoulder_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1" effort="20" velocity="8"/>
  </joint>
  <link name="l_shoulder_2">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/>
    </inertial>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="l_shoulder_1"/>
    <child link="l_shoulder_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="2.5" effort="20" velocity="8"/>
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00765" ixy="0" ixz="0" iyy="0.00765" iyz="0" izz="0.0009"/>
    </inertial>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.22"/></geometry></collision>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="l_shoulder_2"/>
    <child link="l_upper_arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="8"/>
  </joint>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00459" ixy="0" ixz="0" iyy="0.00459" iyz="0" izz="0.00054"/>
    </inertial>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.22"/></geometry></collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.3" effort="20" velocity="8"/>
  </joint>
  <link name="l_wrist_1">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.66667e-05" ixy="0" ixz="0" iyy="2.66667e-05" iyz="0" izz="2.66667e-05"/>
    </inertial>
  </link>
  <joint name="l_wrist_yaw" type="revolute">
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <parent link="l_forearm"/>
    <child link="l_wrist_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="8"/>
  </joint>
  <link name="l_wrist_2">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.66667e-05" ixy="0" ixz="0" iyy="2.66667e-05" iyz="0" izz="2.66667e-05"/>
    </inertial>
  </link>
  <joint name="l_wrist_pitch" type="revolute">
    <origin xyz="0 0 -0.1" rpy="0 0 0.1"/>
    <parent link="l_wrist_1"/>
    <child link="l_wrist_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="20" velocity="8"/>
  </joint>
  <link name="l_hand">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000106667" ixy="0" ixz="0" iyy="0.000106667" iyz="0" izz="0.000106667"/>
    </inertial>
    <visual><geometry><mesh filename="package://pact_test/l_hand.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://pact_test/l_hand.stl"/></geometry></collision>
  </link>
  <joint name="l_wrist_roll" type="continuous">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="l_wrist_2"/>
    <child link="l_hand"/>
    <axis xyz="1 0 0"/>
    <limit effort="20" velocity="8"/>
  </joint>
  <link name="l_thumb">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.13542e-05" ixy="0" ixz="0" iyy="1.13542e-05" iyz="0" izz="1.875e-06"/>
    </inertial>
  </link>
  <joint name="l_thumb_joint" type="revolute">
    <origin xyz="0.02 0 -0.03" rpy="0 0 0"/>
    <parent link="l_hand"/>
    <child link="l_thumb"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="1.2" effort="2" velocity="8"/>
  </joint>
  <!-- Point mass. -->
  <link name="l_palm">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="l_palm_joint" type="fixed">
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <parent link="l_hand"/>
    <child link="l_palm"/>
  </joint>
  <link name="r_shoulder_1">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/>
    </inertial>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="0 -0.22 0.32" rpy="-0.2 0 0"/>
    <parent link="chest"/>
    <child link="r_shoulder_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1" effort="20" velocity="8"/>
  </joint>
  <link name="r_shoulder_2">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/>
    </inertial>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="r_shoulder_1"/>
    <child link="r_shoulder_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="0.2" effort="20" velocity="8"/>
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.00765" ixy="0" ixz="0" iyy="0.00765" iyz="0" izz="0.0009"/>
    </inertial>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.22"/></geometry></collision>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="r_shoulder_2"/>
    <child link="r_upper_arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="8"/>
  </joint>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00459" ixy="0" ixz="0" iyy="0.00459" iyz="0" izz="0.00054"/>
    </inertial>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.22"/></geometry></collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <origin xyz="0 0 -0.26" rpy="0 0 0"/>
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.3" effort="20" velocity="8"/>
  </joint>
  <link name="r_wrist_1">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.66667e-05" ixy="0" ixz="0" iyy="2.66667e-05" iyz="0" izz="2.66667e-05"/>
    </inertial>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <parent link="r_forearm"/>
    <child link="r_wrist_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="20" velocity="8"/>
  </joint>
  <link name="r_wrist_2">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.66667e-05" ixy="0" ixz="0" iyy="2.66667e-05" iyz="0" izz="2.66667e-05"/>
    </inertial>
  </link>
  <joint name="r_wrist_pitch" type="revolute">
    <origin xyz="0 0 -0.1" rpy="0 0 0.1"/>
    <parent link="r_wrist_1"/>
    <child link="r_wrist_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="20" velocity="8"/>
  </joint>
  <link name="r_hand">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000106667" ixy="0" ixz="0" iyy="0.000106667" iyz="0" izz="0.000106667"/>
    </inertial>
    <visual><geometry><mesh filename="package://pact_test/r_hand.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://pact_test/r_hand.stl"/></geometry></collision>
  </link>
  <joint name="r_wrist_roll" type="continuous">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="r_wrist_2"/>
    <child link="r_hand"/>
    <axis xyz="1 0 0"/>
    <limit effort="20" velocity="8"/>
  </joint>
  <link name="r_thumb">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.13542e-05" ixy="0" ixz="0" iyy="1.13542e-05" iyz="0" izz="1.875e-06"/>
    </inertial>
  </link>
  <joint name="r_thumb_joint" type="revolute">
    <origin xyz="0.02 0 -0.03" rpy="0 0 0"/>
    <parent link="r_hand"/>
    <child link="r_thumb"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="1.2" effort="2" velocity="8"/>
  </joint>
  <!-- Point mass. -->
  <link name="r_palm">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="r_palm_joint" type="fixed">
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <parent link="r_hand"/>
    <child link="r_palm"/>
  </joint>
  <link name="l_hip_1">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="0 0.1 -0.08" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="l_hip_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="0.5" effort="120" velocity="8"/>
  </joint>
  <link name="l_hip_2">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="l_hip_1"/>
    <child link="l_hip_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.7" effort="120" velocity="8"/>
  </joint>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.0495833" ixy="0" ixz="0" iyy="0.0495833" iyz="0" izz="0.00583333"/>
    </inertial>
    <collision><origin xyz="0 0 -0.2" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.38"/></geometry></collision>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="l_hip_2"/>
    <child link="l_thigh"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9" upper="0.9" effort="120" velocity="8"/>
  </joint>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.0325833" ixy="0" ixz="0" iyy="0.0325833" iyz="0" izz="0.00383333"/>
    </inertial>
    <collision><origin xyz="0 0 -0.2" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.36"/></geometry></collision>
  </link>
  <joint name="l_knee" type="revolute">
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="120" velocity="8"/>
  </joint>
  <link name="l_ankle">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00018" ixy="0" ixz="0" iyy="0.00018" iyz="0" izz="0.00018"/>
    </inertial>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="l_shank"/>
    <child link="l_ankle"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="120" velocity="8"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.02 0 -0.03" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00087" ixy="0" ixz="0" iyy="0.00444" iyz="0" izz="0.00507"/>
    </inertial>
    <collision><origin xyz="0.03 0 -0.04" rpy="0 0 0"/><geometry><box size="0.24 0.1 0.04"/></geometry></collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="l_ankle"/>
    <child link="l_foot"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="120" velocity="8"/>
  </joint>
  <!-- Point mass. -->
  <link name="l_sole">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="l_sole_joint" type="fixed">
    <origin xyz="0.03 0 -0.06" rpy="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_sole"/>
  </joint>
  <link name="r_hip_1">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="0 -0.1 -0.08" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="r_hip_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="0.5" effort="120" velocity="8"/>
  </joint>
  <link name="r_hip_2">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00036" ixy="0" ixz="0" iyy="0.00036" iyz="0" izz="0.00036"/>
    </inertial>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="r_hip_1"/>
    <child link="r_hip_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.7" upper="0.5" effort="120" velocity="8"/>
  </joint>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.0495833" ixy="0" ixz="0" iyy="0.0495833" iyz="0" izz="0.00583333"/>
    </inertial>
    <collision><origin xyz="0 0 -0.2" rpy="0 0 0"/><geometry><cylinder radius="0.07" length="0.38"/></geometry></collision>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="r_hip_2"/>
    <child link="r_thigh"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.9" upper="0.9" effort="120" velocity="8"/>
  </joint>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0 -0.19" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.0325833" ixy="0" ixz="0" iyy="0.0325833" iyz="0" izz="0.00383333"/>
    </inertial>
    <collision><origin xyz="0 0 -0.2" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.36"/></geometry></collision>
  </link>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 0 -0.42" rpy="0 0 0"/>
    <parent link="r_thigh"/>
    <child link="r_shank"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="120" velocity="8"/>
  </joint>
  <link name="r_ankle">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00018" ixy="0" ixz="0" iyy="0.00018" iyz="0" izz="0.00018"/>
    </inertial>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="r_shank"/>
    <child link="r_ankle"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="120" velocity="8"/>
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.02 0 -0.03" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00087" ixy="0" ixz="0" iyy="0.00444" iyz="0" izz="0.00507"/>
    </inertial>
    <collision><origin xyz="0.03 0 -0.04" rpy="0 0 0"/><geometry><box size="0.24 0.1 0.04"/></geometry></collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="r_ankle"/>
    <child link="r_foot"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="120" velocity="8"/>
  </joint>
  <!-- Point mass. -->
  <link name="r_sole">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.04"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="r_sole_joint" type="fixed">
    <origin xyz="0.03 0 -0.06" rpy="0 0 0"/>
    <parent link="r_foot"/>
    <child link="r_sole"/>
  </joint>
</robot>
