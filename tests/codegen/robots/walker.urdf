<?xml version="1.0"?>
<!-- A test robot of pact's own making (tests/codegen): the floating base (pelvis) is below the URDF root base_link, and the torso hangs on base_link; point masses on fixed links; a locked revolute and a locked prismatic joint; continuous wrists; mesh-only links not asked to collide. -->
<robot name="walker">
  <!-- The URDF root. The floating base is pelvis below it, so this link merges into the base body. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0.01 0 0.02" rpy="0.1 0.2 0.3"/>
      <mass value="1.2"/>
      <inertia ixx="0.00725" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.01025"/>
    </inertial>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.2 0.25 0.1"/></geometry></collision>
  </link>
  <!-- A point mass: mass, no inertia tensor. -->
  <link name="imu_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="imu_joint" type="fixed">
    <origin xyz="0.05 0 0.1" rpy="0.1 0 0.3"/>
    <parent link="base_link"/>
    <child link="imu_link"/>
  </joint>
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.0375" ixy="0" ixz="0" iyy="0.0236333" iyz="0" izz="0.0461333"/>
    </inertial>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.22 0.3 0.15"/></geometry></collision>
  </link>
  <joint name="base_to_pelvis" type="fixed">
    <origin xyz="0.02 0 -0.08" rpy="0 0.15 0.05"/>
    <parent link="base_link"/>
    <child link="pelvis"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0.01 0 0.2" rpy="0 0.1 0"/>
      <mass value="6"/>
      <inertia ixx="0.125" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.065"/>
    </inertial>
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><cylinder radius="0.12" length="0.4"/></geometry></collision>
  </link>
  <joint name="torso_pitch" type="revolute">
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="torso"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.2" effort="80" velocity="8"/>
  </joint>
  <link name="neck">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002225" ixy="0" ixz="0" iyy="0.0002225" iyz="0" izz="0.000125"/>
    </inertial>
  </link>
  <joint name="neck_yaw" type="revolute">
    <origin xyz="0 0 0.42" rpy="0 0 0"/>
    <parent link="torso"/>
    <child link="neck"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.8" upper="0.8" effort="30" velocity="8"/>
  </joint>
  <!-- Collides only as a mesh, and is not asked to. -->
  <link name="head">
    <inertial>
      <origin xyz="0.02 0 0.08" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.004575" ixy="0" ixz="0" iyy="0.004575" iyz="0" izz="0.00375"/>
    </inertial>
    <visual><geometry><mesh filename="package://pact_test/head.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://pact_test/head.stl"/></geometry></collision>
  </link>
  <joint name="neck_pitch" type="revolute">
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <parent link="neck"/>
    <child link="head"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="30" velocity="8"/>
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00605917" ixy="0" ixz="0" iyy="0.00605917" iyz="0" izz="0.00066"/>
    </inertial>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <origin xyz="0 0.2 0.35" rpy="0.1 0 0"/>
    <parent link="torso"/>
    <child link="l_upper_arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="1" effort="30" velocity="8"/>
  </joint>
  <link name="l_shoulder_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="5.33333e-05" ixy="0" ixz="0" iyy="5.33333e-05" iyz="0" izz="5.33333e-05"/>
    </inertial>
  </link>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.00296917" ixy="0" ixz="0" iyy="0.00296917" iyz="0" izz="0.000291667"/>
    </inertial>
    <visual><geometry><mesh filename="package://pact_test/l_forearm.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://pact_test/l_forearm.stl"/></geometry></collision>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="l_upper_arm"/>
    <child link="l_shoulder_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="2" effort="30" velocity="8"/>
  </joint>
  <joint name="l_elbow" type="revolute">
    <origin xyz="0 0 -0.25" rpy="0 0 0.2"/>
    <parent link="l_shoulder_link"/>
    <child link="l_forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.1" upper="2.2" effort="30" velocity="8"/>
  </joint>
  <!-- The left hand is point masses only (wrist, hand, three pads); together they are a rigid body. -->
  <link name="l_wrist">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="l_wrist_roll" type="continuous">
    <origin xyz="0 0 -0.22" rpy="0.3 0 0"/>
    <parent link="l_forearm"/>
    <child link="l_wrist"/>
    <axis xyz="0 0 1"/>
    <limit effort="5" velocity="10"/>
  </joint>
  <link name="l_hand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
    <collision><origin xyz="0 0 -0.03" rpy="0 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="l_hand_joint" type="fixed">
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <parent link="l_wrist"/>
    <child link="l_hand"/>
  </joint>
  <link name="l_pad_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="l_pad_1_joint" type="fixed">
    <origin xyz="0.03 0.01 -0.05" rpy="0 0 0"/>
    <parent link="l_hand"/>
    <child link="l_pad_1"/>
  </joint>
  <link name="l_pad_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="l_pad_2_joint" type="fixed">
    <origin xyz="-0.02 0.02 -0.05" rpy="0 0 0"/>
    <parent link="l_hand"/>
    <child link="l_pad_2"/>
  </joint>
  <link name="l_pad_3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="l_pad_3_joint" type="fixed">
    <origin xyz="0 -0.03 -0.06" rpy="0 0 0"/>
    <parent link="l_hand"/>
    <child link="l_pad_3"/>
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.12" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.00605917" ixy="0" ixz="0" iyy="0.00605917" iyz="0" izz="0.00066"/>
    </inertial>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <origin xyz="0 -0.2 0.35" rpy="-0.1 0 0"/>
    <parent link="torso"/>
    <child link="r_upper_arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="1" effort="30" velocity="8"/>
  </joint>
  <link name="r_shoulder_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="5.33333e-05" ixy="0" ixz="0" iyy="5.33333e-05" iyz="0" izz="5.33333e-05"/>
    </inertial>
  </link>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.00296917" ixy="0" ixz="0" iyy="0.00296917" iyz="0" izz="0.000291667"/>
    </inertial>
    <visual><geometry><mesh filename="package://pact_test/r_forearm.stl"/></geometry></visual>
    <collision><geometry><mesh filename="package://pact_test/r_forearm.stl"/></geometry></collision>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
    <parent link="r_upper_arm"/>
    <child link="r_shoulder_link"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.3" upper="2" effort="30" velocity="8"/>
  </joint>
  <joint name="r_elbow" type="revolute">
    <origin xyz="0 0 -0.25" rpy="0 0 -0.2"/>
    <parent link="r_shoulder_link"/>
    <child link="r_forearm"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.1" upper="2.2" effort="30" velocity="8"/>
  </joint>
  <link name="r_wrist">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="r_wrist_roll" type="continuous">
    <origin xyz="0 0 -0.22" rpy="0.3 0 0"/>
    <parent link="r_forearm"/>
    <child link="r_wrist"/>
    <axis xyz="0 0 1"/>
    <limit effort="5" velocity="10"/>
  </joint>
  <link name="r_hand">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0002725" ixy="0" ixz="0" iyy="0.00041" iyz="0" izz="0.0001825"/>
    </inertial>
    <collision><origin xyz="0 0 -0.04" rpy="0 0 0"/><geometry><box size="0.08 0.03 0.1"/></geometry></collision>
  </link>
  <joint name="r_hand_joint" type="fixed">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="r_wrist"/>
    <child link="r_hand"/>
  </joint>
  <link name="r_finger">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.20833e-05" ixy="0" ixz="0" iyy="1.08333e-05" iyz="0" izz="2.08333e-06"/>
    </inertial>
  </link>
  <joint name="r_gripper" type="prismatic">
    <origin xyz="0.03 0 -0.08" rpy="0 0 0"/>
    <parent link="r_hand"/>
    <child link="r_finger"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="30" velocity="8"/>
  </joint>
  <link name="l_hip_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <origin xyz="0 0.1 -0.08" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="l_hip_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="0.6" effort="100" velocity="8"/>
  </joint>
  <link name="l_hip_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00049" ixy="0" ixz="0" iyy="0.00049" iyz="0" izz="0.00049"/>
    </inertial>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="l_hip_1"/>
    <child link="l_hip_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.6" effort="100" velocity="8"/>
  </joint>
  <link name="l_thigh">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0.05 0"/>
      <mass value="3"/>
      <inertia ixx="0.0425" ixy="0" ixz="0" iyy="0.0425" iyz="0" izz="0.005"/>
    </inertial>
    <collision><origin xyz="0 0 -0.18" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.36"/></geometry></collision>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <parent link="l_hip_2"/>
    <child link="l_thigh"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.8" upper="0.8" effort="60" velocity="8"/>
  </joint>
  <link name="l_shank">
    <inertial>
      <origin xyz="0 0 -0.17" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0251333" ixy="0" ixz="0" iyy="0.0251333" iyz="0" izz="0.00213333"/>
    </inertial>
  </link>
  <joint name="l_knee" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="l_thigh"/>
    <child link="l_shank"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.2" upper="0.05" effort="120" velocity="8"/>
  </joint>
  <link name="l_ankle_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/>
    </inertial>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.38" rpy="0 0 0"/>
    <parent link="l_shank"/>
    <child link="l_ankle_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7" upper="0.7" effort="80" velocity="8"/>
  </joint>
  <link name="l_ankle_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="5.33333e-05" ixy="0" ixz="0" iyy="5.33333e-05" iyz="0" izz="5.33333e-05"/>
    </inertial>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <origin xyz="0 0 -0.01" rpy="0 0 0.02"/>
    <parent link="l_ankle_1"/>
    <child link="l_ankle_2"/>
    <axis xyz="1 0 0.05"/>
    <limit lower="-0.4" upper="0.4" effort="60" velocity="8"/>
  </joint>
  <!-- An F/T sensor frame: a point mass. -->
  <link name="l_ft_sensor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="l_ft_joint" type="fixed">
    <origin xyz="0 0 -0.03" rpy="3.14159 0 0"/>
    <parent link="l_ankle_2"/>
    <child link="l_ft_sensor"/>
  </joint>
  <link name="l_foot">
    <inertial>
      <origin xyz="0.03 0 0.02" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000726667" ixy="0" ixz="0" iyy="0.00328667" iyz="0" izz="0.00389333"/>
    </inertial>
    <collision><origin xyz="0.03 0 0.02" rpy="0 0 0"/><geometry><box size="0.22 0.1 0.03"/></geometry></collision>
  </link>
  <joint name="l_foot_joint" type="fixed">
    <origin xyz="0 0 0.02" rpy="3.14159 0 0"/>
    <parent link="l_ft_sensor"/>
    <child link="l_foot"/>
  </joint>
  <!-- A point mass on a fixed link (the issue's repro: mass 0.05, zero inertia). -->
  <link name="l_sole">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="l_sole_joint" type="fixed">
    <origin xyz="0.03 0 -0.035" rpy="0 0 0"/>
    <parent link="l_foot"/>
    <child link="l_sole"/>
  </joint>
  <link name="r_hip_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <origin xyz="0 -0.1 -0.08" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="r_hip_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="0.6" effort="100" velocity="8"/>
  </joint>
  <link name="r_hip_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00049" ixy="0" ixz="0" iyy="0.00049" iyz="0" izz="0.00049"/>
    </inertial>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <origin xyz="0 0 -0.02" rpy="0 0 0"/>
    <parent link="r_hip_1"/>
    <child link="r_hip_2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.6" effort="100" velocity="8"/>
  </joint>
  <link name="r_thigh">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0.05 0"/>
      <mass value="3"/>
      <inertia ixx="0.0425" ixy="0" ixz="0" iyy="0.0425" iyz="0" izz="0.005"/>
    </inertial>
    <collision><origin xyz="0 0 -0.18" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.36"/></geometry></collision>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
    <parent link="r_hip_2"/>
    <child link="r_thigh"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.8" upper="0.8" effort="60" velocity="8"/>
  </joint>
  <link name="r_shank">
    <inertial>
      <origin xyz="0 0 -0.17" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0251333" ixy="0" ixz="0" iyy="0.0251333" iyz="0" izz="0.00213333"/>
    </inertial>
  </link>
  <joint name="r_knee" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="r_thigh"/>
    <child link="r_shank"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.2" upper="0.05" effort="120" velocity="8"/>
  </joint>
  <link name="r_ankle_1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="8e-05" ixy="0" ixz="0" iyy="8e-05" iyz="0" izz="8e-05"/>
    </inertial>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <origin xyz="0 0 -0.38" rpy="0 0 0"/>
    <parent link="r_shank"/>
    <child link="r_ankle_1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.7" upper="0.7" effort="80" velocity="8"/>
  </joint>
  <link name="r_ankle_2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="5.33333e-05" ixy="0" ixz="0" iyy="5.33333e-05" iyz="0" izz="5.33333e-05"/>
    </inertial>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <origin xyz="0 0 -0.01" rpy="0 0 -0.02"/>
    <parent link="r_ankle_1"/>
    <child link="r_ankle_2"/>
    <axis xyz="1 0 0.05"/>
    <limit lower="-0.4" upper="0.4" effort="60" velocity="8"/>
  </joint>
  <!-- An F/T sensor frame: a point mass. -->
  <link name="r_ft_sensor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.08"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="r_ft_joint" type="fixed">
    <origin xyz="0 0 -0.03" rpy="3.14159 0 0"/>
    <parent link="r_ankle_2"/>
    <child link="r_ft_sensor"/>
  </joint>
  <link name="r_foot">
    <inertial>
      <origin xyz="0.03 0 0.02" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.000726667" ixy="0" ixz="0" iyy="0.00328667" iyz="0" izz="0.00389333"/>
    </inertial>
    <collision><origin xyz="0.03 0 0.02" rpy="0 0 0"/><geometry><box size="0.22 0.1 0.03"/></geometry></collision>
  </link>
  <joint name="r_foot_joint" type="fixed">
    <origin xyz="0 0 0.02" rpy="3.14159 0 0"/>
    <parent link="r_ft_sensor"/>
    <child link="r_foot"/>
  </joint>
  <!-- A point mass on a fixed link (the issue's repro: mass 0.05, zero inertia). -->
  <link name="r_sole">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="r_sole_joint" type="fixed">
    <origin xyz="0.03 0 -0.035" rpy="0 0 0"/>
    <parent link="r_foot"/>
    <child link="r_sole"/>
  </joint>
</robot>
