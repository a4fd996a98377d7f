<?xml version="1.0"?>
<!--
  Pholus: dual-arm wheeled quadruped (41 actuated joints, 92 kg), the robot of Sun, You et al.,
  RA-L 2020, Sec. IV. The hylo project's own model: written by robot/urdf/make_pholus.py (edit the
  figures there and re-run it), with Centauro's leg geometry. Simple geometry only (boxes and
  cylinders; wheels are cylinders of radius 0.078 m and width 0.07 m along their spin axes).

  Neutral pose (all joints 0): standing, knees bent by 0.40 rad (front knees forward, hind knees
  backward), steering axes vertical, wheel centres at (+-0.25, +-0.222, -0.847) m from the pelvis,
  wheel spin axes along +y. All pitch and wheel axes point along +y and all yaw axes along +z, so
  a positive wheel rate rolls forward. wheel_hub_<leg> is a non-spinning frame at the wheel centre,
  fixed to foot_<leg> (it steers with ankle_yaw_<leg> but does not spin with wheel_<leg>).
-->
<robot name="pholus">
  <material name="body"><color rgba="0.85 0.85 0.88 1"/></material>
  <material name="joint"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="tyre"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="accent"><color rgba="0.9 0.45 0.1 1"/></material>

  <!-- floating base -->
  <link name="pelvis">
    <inertial>
      <origin xyz="-0.1 0 0" rpy="0 0 0"/>
      <mass value="16.5"/>
      <inertia ixx="0.1375" ixy="0" ixz="0" iyy="0.5253875" iyz="0" izz="0.6353875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.61 0.3 0.1"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><box size="0.61 0.3 0.1"/></geometry>
    </collision>
  </link>
  <!-- IMU frame at the pelvis origin -->
  <link name="imu"/>
  <joint name="imu_fixed" type="fixed">
    <parent link="pelvis"/>
    <child link="imu"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ====================== leg lf ====================== -->
  <joint name="hip_yaw_lf" type="revolute">
    <parent link="pelvis"/>
    <child link="hip_lf"/>
    <origin xyz="0.25 0.125 -0.0566" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.94" upper="2.51" effort="304" velocity="8.8"/>
  </joint>
  <link name="hip_lf">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.002212708333" ixy="0" ixz="0" iyy="0.002212708333" iyz="0" izz="0.00287375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.07"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.07"/></geometry>
    </collision>
  </link>
  <joint name="hip_pitch_lf" type="revolute">
    <parent link="hip_lf"/>
    <child link="thigh_lf"/>
    <origin xyz="0 0 -0.0625" rpy="0 -0.1594801834 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="304" velocity="8.8"/>
  </joint>
  <link name="thigh_lf">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0168975" ixy="0" ixz="0" iyy="0.0168975" iyz="0" izz="0.003375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="knee_pitch_lf" type="revolute">
    <parent link="thigh_lf"/>
    <child link="shank_lf"/>
    <origin xyz="0 0 -0.3" rpy="0 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4" upper="2" effort="304" velocity="8.8"/>
  </joint>
  <link name="shank_lf">
    <inertial>
      <origin xyz="0 0.097 -0.11" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.005015208333" ixy="0" ixz="0" iyy="0.005015208333" iyz="0" izz="0.00192375"/>
    </inertial>
    <visual>
      <origin xyz="0 0.097 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0.097 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0485 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.147 0.07"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0.0485 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.147 0.07"/></geometry>
    </collision>
  </link>
  <joint name="ankle_pitch_lf" type="revolute">
    <parent link="shank_lf"/>
    <child link="ankle_lf"/>
    <origin xyz="0 0.097 -0.2" rpy="0 -0.2405198166 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="2.3" effort="147" velocity="8.1"/>
  </joint>
  <link name="ankle_lf">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00113" ixy="0" ixz="0" iyy="0.00113" iyz="0" izz="0.00128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.07"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.07"/></geometry>
    </collision>
  </link>
  <joint name="ankle_yaw_lf" type="revolute">
    <parent link="ankle_lf"/>
    <child link="foot_lf"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="35" velocity="20"/>
  </joint>
  <link name="foot_lf">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00244" ixy="0" ixz="0" iyy="0.00244" iyz="0" izz="0.00096"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
    </collision>
  </link>
  <!-- non-spinning wheel-hub frame at the wheel centre (turns with steering) -->
  <link name="wheel_hub_lf"/>
  <joint name="wheel_hub_lf_fixed" type="fixed">
    <parent link="foot_lf"/>
    <child link="wheel_hub_lf"/>
    <origin xyz="0 0 -0.2374" rpy="0 0 0"/>
  </joint>
  <joint name="wheel_lf" type="continuous">
    <parent link="foot_lf"/>
    <child link="wheel_link_lf"/>
    <origin xyz="0 0 -0.2374" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="35" velocity="20"/>
  </joint>
  <link name="wheel_link_lf">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.003279866667" ixy="0" ixz="0" iyy="0.0051714" iyz="0" izz="0.003279866667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.078" length="0.07"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.078" length="0.07"/></geometry>
    </collision>
  </link>

  <!-- ====================== leg rf ====================== -->
  <joint name="hip_yaw_rf" type="revolute">
    <parent link="pelvis"/>
    <child link="hip_rf"/>
    <origin xyz="0.25 -0.125 -0.0566" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.51" upper="0.94" effort="304" velocity="8.8"/>
  </joint>
  <link name="hip_rf">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.002212708333" ixy="0" ixz="0" iyy="0.002212708333" iyz="0" izz="0.00287375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.07"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.07"/></geometry>
    </collision>
  </link>
  <joint name="hip_pitch_rf" type="revolute">
    <parent link="hip_rf"/>
    <child link="thigh_rf"/>
    <origin xyz="0 0 -0.0625" rpy="0 -0.1594801834 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="304" velocity="8.8"/>
  </joint>
  <link name="thigh_rf">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0168975" ixy="0" ixz="0" iyy="0.0168975" iyz="0" izz="0.003375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="knee_pitch_rf" type="revolute">
    <parent link="thigh_rf"/>
    <child link="shank_rf"/>
    <origin xyz="0 0 -0.3" rpy="0 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.4" upper="2" effort="304" velocity="8.8"/>
  </joint>
  <link name="shank_rf">
    <inertial>
      <origin xyz="0 -0.097 -0.11" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.005015208333" ixy="0" ixz="0" iyy="0.005015208333" iyz="0" izz="0.00192375"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.097 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 -0.097 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.0485 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.147 0.07"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 -0.0485 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.147 0.07"/></geometry>
    </collision>
  </link>
  <joint name="ankle_pitch_rf" type="revolute">
    <parent link="shank_rf"/>
    <child link="ankle_rf"/>
    <origin xyz="0 -0.097 -0.2" rpy="0 -0.2405198166 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="2.3" effort="147" velocity="8.1"/>
  </joint>
  <link name="ankle_rf">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00113" ixy="0" ixz="0" iyy="0.00113" iyz="0" izz="0.00128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.07"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.07"/></geometry>
    </collision>
  </link>
  <joint name="ankle_yaw_rf" type="revolute">
    <parent link="ankle_rf"/>
    <child link="foot_rf"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="35" velocity="20"/>
  </joint>
  <link name="foot_rf">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00244" ixy="0" ixz="0" iyy="0.00244" iyz="0" izz="0.00096"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
    </collision>
  </link>
  <!-- non-spinning wheel-hub frame at the wheel centre (turns with steering) -->
  <link name="wheel_hub_rf"/>
  <joint name="wheel_hub_rf_fixed" type="fixed">
    <parent link="foot_rf"/>
    <child link="wheel_hub_rf"/>
    <origin xyz="0 0 -0.2374" rpy="0 0 0"/>
  </joint>
  <joint name="wheel_rf" type="continuous">
    <parent link="foot_rf"/>
    <child link="wheel_link_rf"/>
    <origin xyz="0 0 -0.2374" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="35" velocity="20"/>
  </joint>
  <link name="wheel_link_rf">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.003279866667" ixy="0" ixz="0" iyy="0.0051714" iyz="0" izz="0.003279866667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.078" length="0.07"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.078" length="0.07"/></geometry>
    </collision>
  </link>

  <!-- ====================== leg lh ====================== -->
  <joint name="hip_yaw_lh" type="revolute">
    <parent link="pelvis"/>
    <child link="hip_lh"/>
    <origin xyz="-0.25 0.125 -0.0566" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.51" upper="0.94" effort="304" velocity="8.8"/>
  </joint>
  <link name="hip_lh">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.002212708333" ixy="0" ixz="0" iyy="0.002212708333" iyz="0" izz="0.00287375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.07"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.07"/></geometry>
    </collision>
  </link>
  <joint name="hip_pitch_lh" type="revolute">
    <parent link="hip_lh"/>
    <child link="thigh_lh"/>
    <origin xyz="0 0 -0.0625" rpy="0 0.1594801834 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="304" velocity="8.8"/>
  </joint>
  <link name="thigh_lh">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0168975" ixy="0" ixz="0" iyy="0.0168975" iyz="0" izz="0.003375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="knee_pitch_lh" type="revolute">
    <parent link="thigh_lh"/>
    <child link="shank_lh"/>
    <origin xyz="0 0 -0.3" rpy="0 -0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.4" effort="304" velocity="8.8"/>
  </joint>
  <link name="shank_lh">
    <inertial>
      <origin xyz="0 0.097 -0.11" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.005015208333" ixy="0" ixz="0" iyy="0.005015208333" iyz="0" izz="0.00192375"/>
    </inertial>
    <visual>
      <origin xyz="0 0.097 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0.097 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.0485 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.147 0.07"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0.0485 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.147 0.07"/></geometry>
    </collision>
  </link>
  <joint name="ankle_pitch_lh" type="revolute">
    <parent link="shank_lh"/>
    <child link="ankle_lh"/>
    <origin xyz="0 0.097 -0.2" rpy="0 0.2405198166 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="2.3" effort="147" velocity="8.1"/>
  </joint>
  <link name="ankle_lh">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00113" ixy="0" ixz="0" iyy="0.00113" iyz="0" izz="0.00128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.07"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.07"/></geometry>
    </collision>
  </link>
  <joint name="ankle_yaw_lh" type="revolute">
    <parent link="ankle_lh"/>
    <child link="foot_lh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="35" velocity="20"/>
  </joint>
  <link name="foot_lh">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00244" ixy="0" ixz="0" iyy="0.00244" iyz="0" izz="0.00096"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
    </collision>
  </link>
  <!-- non-spinning wheel-hub frame at the wheel centre (turns with steering) -->
  <link name="wheel_hub_lh"/>
  <joint name="wheel_hub_lh_fixed" type="fixed">
    <parent link="foot_lh"/>
    <child link="wheel_hub_lh"/>
    <origin xyz="0 0 -0.2374" rpy="0 0 0"/>
  </joint>
  <joint name="wheel_lh" type="continuous">
    <parent link="foot_lh"/>
    <child link="wheel_link_lh"/>
    <origin xyz="0 0 -0.2374" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="35" velocity="20"/>
  </joint>
  <link name="wheel_link_lh">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.003279866667" ixy="0" ixz="0" iyy="0.0051714" iyz="0" izz="0.003279866667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.078" length="0.07"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.078" length="0.07"/></geometry>
    </collision>
  </link>

  <!-- ====================== leg rh ====================== -->
  <joint name="hip_yaw_rh" type="revolute">
    <parent link="pelvis"/>
    <child link="hip_rh"/>
    <origin xyz="-0.25 -0.125 -0.0566" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.94" upper="2.51" effort="304" velocity="8.8"/>
  </joint>
  <link name="hip_rh">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.002212708333" ixy="0" ixz="0" iyy="0.002212708333" iyz="0" izz="0.00287375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.07"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.055" length="0.07"/></geometry>
    </collision>
  </link>
  <joint name="hip_pitch_rh" type="revolute">
    <parent link="hip_rh"/>
    <child link="thigh_rh"/>
    <origin xyz="0 0 -0.0625" rpy="0 0.1594801834 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="304" velocity="8.8"/>
  </joint>
  <link name="thigh_rh">
    <inertial>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.0168975" ixy="0" ixz="0" iyy="0.0168975" iyz="0" izz="0.003375"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.13" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.26"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="knee_pitch_rh" type="revolute">
    <parent link="thigh_rh"/>
    <child link="shank_rh"/>
    <origin xyz="0 0 -0.3" rpy="0 -0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.4" effort="304" velocity="8.8"/>
  </joint>
  <link name="shank_rh">
    <inertial>
      <origin xyz="0 -0.097 -0.11" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.005015208333" ixy="0" ixz="0" iyy="0.005015208333" iyz="0" izz="0.00192375"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.097 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 -0.097 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.0485 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.147 0.07"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 -0.0485 0" rpy="0 0 0"/>
      <geometry><box size="0.09 0.147 0.07"/></geometry>
    </collision>
  </link>
  <joint name="ankle_pitch_rh" type="revolute">
    <parent link="shank_rh"/>
    <child link="ankle_rh"/>
    <origin xyz="0 -0.097 -0.2" rpy="0 0.2405198166 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="2.3" effort="147" velocity="8.1"/>
  </joint>
  <link name="ankle_rh">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00113" ixy="0" ixz="0" iyy="0.00113" iyz="0" izz="0.00128"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.07"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.07"/></geometry>
    </collision>
  </link>
  <joint name="ankle_yaw_rh" type="revolute">
    <parent link="ankle_rh"/>
    <child link="foot_rh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="35" velocity="20"/>
  </joint>
  <link name="foot_rh">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00244" ixy="0" ixz="0" iyy="0.00244" iyz="0" izz="0.00096"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.14"/></geometry>
    </collision>
  </link>
  <!-- non-spinning wheel-hub frame at the wheel centre (turns with steering) -->
  <link name="wheel_hub_rh"/>
  <joint name="wheel_hub_rh_fixed" type="fixed">
    <parent link="foot_rh"/>
    <child link="wheel_hub_rh"/>
    <origin xyz="0 0 -0.2374" rpy="0 0 0"/>
  </joint>
  <joint name="wheel_rh" type="continuous">
    <parent link="foot_rh"/>
    <child link="wheel_link_rh"/>
    <origin xyz="0 0 -0.2374" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="35" velocity="20"/>
  </joint>
  <link name="wheel_link_rh">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.003279866667" ixy="0" ixz="0" iyy="0.0051714" iyz="0" izz="0.003279866667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.078" length="0.07"/></geometry>
      <material name="tyre"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.078" length="0.07"/></geometry>
    </collision>
  </link>

  <!-- ====================== torso, neck and head ====================== -->
  <joint name="torso_yaw" type="revolute">
    <parent link="pelvis"/>
    <child link="torso"/>
    <origin xyz="0.1 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="147" velocity="5.7"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.19" rpy="0 0 0"/>
      <mass value="11.5"/>
      <inertia ixx="0.3637833333" ixy="0" ixz="0" iyy="0.1625333333" iyz="0" izz="0.2779166667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.19" rpy="0 0 0"/>
      <geometry><box size="0.2 0.5 0.36"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.19" rpy="0 0 0"/>
      <geometry><box size="0.2 0.5 0.36"/></geometry>
    </collision>
  </link>
  <joint name="neck_yaw" type="revolute">
    <parent link="torso"/>
    <child link="neck"/>
    <origin xyz="0 0 0.42" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785" upper="0.785" effort="35" velocity="5.7"/>
  </joint>
  <link name="neck">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0002433333333" ixy="0" ixz="0" iyy="0.0002433333333" iyz="0" izz="0.00032"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="neck_pitch" type="revolute">
    <parent link="neck"/>
    <child link="head"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.35" upper="0.785" effort="35" velocity="5.7"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0.03 0 0.1255" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.01178666667" ixy="0" ixz="0" iyy="0.009653333333" iyz="0" izz="0.01077333333"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 0.1255" rpy="0 0 0"/>
      <geometry><box size="0.18 0.22 0.2"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0.1255" rpy="0 0 0"/>
      <geometry><box size="0.18 0.22 0.2"/></geometry>
    </collision>
  </link>
  <!-- top of the head (robot height = head_top z - lowest wheel bottom) -->
  <link name="head_top"/>
  <joint name="head_top_fixed" type="fixed">
    <parent link="head"/>
    <child link="head_top"/>
    <origin xyz="0.03 0 0.2255" rpy="0 0 0"/>
  </joint>

  <!-- ====================== arm l ====================== -->
  <joint name="arm_l_1" type="revolute">
    <parent link="torso"/>
    <child link="arm_l_1_link"/>
    <origin xyz="0 0.305 0.29" rpy="0 0 0"/>
    <axis xyz="0 0.984807753 0.1736481777"/>
    <limit lower="-3.35" upper="1.58" effort="147" velocity="5.7"/>
  </joint>
  <link name="arm_l_1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.002543333333" ixy="0" ixz="0" iyy="0.00242" iyz="0" izz="0.002543333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_l_2" type="revolute">
    <parent link="arm_l_1_link"/>
    <child link="arm_l_2_link"/>
    <origin xyz="0 0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="3.2" effort="147" velocity="5.7"/>
  </joint>
  <link name="arm_l_2_link">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0027375" ixy="0" ixz="0" iyy="0.0027375" iyz="0" izz="0.001875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="arm_l_3" type="revolute">
    <parent link="arm_l_2_link"/>
    <child link="arm_l_3_link"/>
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="147" velocity="8.2"/>
  </joint>
  <link name="arm_l_3_link">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0041375" ixy="0" ixz="0" iyy="0.0041375" iyz="0" izz="0.001875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.16"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="arm_l_4" type="revolute">
    <parent link="arm_l_3_link"/>
    <child link="arm_l_4_link"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.46" upper="0.28" effort="147" velocity="8.2"/>
  </joint>
  <link name="arm_l_4_link">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001339583333" ixy="0" ixz="0" iyy="0.001339583333" iyz="0" izz="0.0010125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_l_5" type="revolute">
    <parent link="arm_l_4_link"/>
    <child link="arm_l_5_link"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="55" velocity="11.6"/>
  </joint>
  <link name="arm_l_5_link">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.003959375" ixy="0" ixz="0" iyy="0.003959375" iyz="0" izz="0.00151875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="arm_l_6" type="revolute">
    <parent link="arm_l_5_link"/>
    <child link="arm_l_6_link"/>
    <origin xyz="0 0 -0.16" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="55" velocity="11.6"/>
  </joint>
  <link name="arm_l_6_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00084" ixy="0" ixz="0" iyy="0.00084" iyz="0" izz="0.00072"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="arm_l_7" type="revolute">
    <parent link="arm_l_6_link"/>
    <child link="arm_l_7_link"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="27" velocity="20.3"/>
  </joint>
  <link name="arm_l_7_link">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00030875" ixy="0" ixz="0" iyy="0.00030875" iyz="0" izz="0.0003675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="hand_l_fixed" type="fixed">
    <parent link="arm_l_7_link"/>
    <child link="hand_l"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
  </joint>
  <!-- hand (fixed to the wrist; merged into arm_*_7_link by the kinematics) -->
  <link name="hand_l">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00296" ixy="0" ixz="0" iyy="0.0026" iyz="0" izz="0.00164"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.08 0.1 0.14"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.08 0.1 0.14"/></geometry>
    </collision>
  </link>

  <!-- ====================== arm r ====================== -->
  <joint name="arm_r_1" type="revolute">
    <parent link="torso"/>
    <child link="arm_r_1_link"/>
    <origin xyz="0 -0.305 0.29" rpy="0 0 0"/>
    <axis xyz="0 -0.984807753 0.1736481777"/>
    <limit lower="-1.58" upper="3.35" effort="147" velocity="5.7"/>
  </joint>
  <link name="arm_r_1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.002543333333" ixy="0" ixz="0" iyy="0.00242" iyz="0" izz="0.002543333333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder radius="0.055" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_r_2" type="revolute">
    <parent link="arm_r_1_link"/>
    <child link="arm_r_2_link"/>
    <origin xyz="0 -0.06 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.2" upper="0.2" effort="147" velocity="5.7"/>
  </joint>
  <link name="arm_r_2_link">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0027375" ixy="0" ixz="0" iyy="0.0027375" iyz="0" izz="0.001875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="arm_r_3" type="revolute">
    <parent link="arm_r_2_link"/>
    <child link="arm_r_3_link"/>
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="147" velocity="8.2"/>
  </joint>
  <link name="arm_r_3_link">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0041375" ixy="0" ixz="0" iyy="0.0041375" iyz="0" izz="0.001875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.16"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="arm_r_4" type="revolute">
    <parent link="arm_r_3_link"/>
    <child link="arm_r_4_link"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.46" upper="0.28" effort="147" velocity="8.2"/>
  </joint>
  <link name="arm_r_4_link">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001339583333" ixy="0" ixz="0" iyy="0.001339583333" iyz="0" izz="0.0010125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
  </link>
  <joint name="arm_r_5" type="revolute">
    <parent link="arm_r_4_link"/>
    <child link="arm_r_5_link"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="55" velocity="11.6"/>
  </joint>
  <link name="arm_r_5_link">
    <inertial>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.003959375" ixy="0" ixz="0" iyy="0.003959375" iyz="0" izz="0.00151875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="arm_r_6" type="revolute">
    <parent link="arm_r_5_link"/>
    <child link="arm_r_6_link"/>
    <origin xyz="0 0 -0.16" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="55" velocity="11.6"/>
  </joint>
  <link name="arm_r_6_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.00084" ixy="0" ixz="0" iyy="0.00084" iyz="0" izz="0.00072"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
    </collision>
  </link>
  <joint name="arm_r_7" type="revolute">
    <parent link="arm_r_6_link"/>
    <child link="arm_r_7_link"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.55" upper="2.55" effort="27" velocity="20.3"/>
  </joint>
  <link name="arm_r_7_link">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00030875" ixy="0" ixz="0" iyy="0.00030875" iyz="0" izz="0.0003675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
      <material name="joint"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="hand_r_fixed" type="fixed">
    <parent link="arm_r_7_link"/>
    <child link="hand_r"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
  </joint>
  <!-- hand (fixed to the wrist; merged into arm_*_7_link by the kinematics) -->
  <link name="hand_r">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00296" ixy="0" ixz="0" iyy="0.0026" iyz="0" izz="0.00164"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.08 0.1 0.14"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.08 0.1 0.14"/></geometry>
    </collision>
  </link>

</robot>
