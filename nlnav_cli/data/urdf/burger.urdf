<?xml version="1.0"?>
<!-- Turtlebot3 Burger (about 1 kg; footprint 0.138 x 0.178 m), written for nlnav from the ROBOTIS spec sheet.
     Frames as in turtlebot3_description: base_footprint on the ground under the wheel axle,
     base_link 0.010 m above it, the body and the LDS-01 (base_scan) behind the axle.
     The wheels (radius 0.033 m, width 0.018 m) turn about +y: a positive joint velocity drives forward.
     A wheel touches the ground with a thin tread on its mid-plane (a full-width cylinder would
     touch at one rim and shift the rolling line); its full width is a box on base_link. -->
<robot name="turtlebot3_burger">
  <link name="base_footprint">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.000e-06" ixy="0" ixz="0" iyy="1.000e-06" iyz="0" izz="1.000e-06"/>
    </inertial>
  </link>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.010" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="-0.032 0 0.0715" rpy="0 0 0"/>
      <mass value="0.74"/>
      <inertia ixx="2.470e-03" ixy="0" ixz="0" iyy="2.435e-03" iyz="0" izz="2.383e-03"/>
    </inertial>
    <visual>
      <origin xyz="-0.032 0 0.0715" rpy="0 0 0"/>
      <geometry><box size="0.138 0.14 0.143"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.032 0 0.0715" rpy="0 0 0"/>
      <geometry><box size="0.138 0.14 0.143"/></geometry>
    </collision>
    <collision>
      <!-- the left wheel's full 18 mm width, clear of the ground: what touches a wall -->
      <origin xyz="0 0.08 0.029" rpy="0 0 0"/>
      <geometry><box size="0.066 0.018 0.054"/></geometry>
    </collision>
    <collision>
      <!-- the right wheel's full 18 mm width, clear of the ground: what touches a wall -->
      <origin xyz="0 -0.08 0.029" rpy="0 0 0"/>
      <geometry><box size="0.066 0.018 0.054"/></geometry>
    </collision>
  </link>
  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.08 0.023" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_left_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.993e-05" ixy="0" ixz="0" iyy="2.993e-05" iyz="0" izz="5.445e-05"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
    </visual>
    <collision>
      <!-- a thin tread: the ground contact stays on the wheel's mid-plane -->
      <geometry><cylinder radius="0.033" length="0.004"/></geometry>
    </collision>
  </link>
  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.08 0.023" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_right_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.993e-05" ixy="0" ixz="0" iyy="2.993e-05" iyz="0" izz="5.445e-05"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.033" length="0.018"/></geometry>
    </visual>
    <collision>
      <!-- a thin tread: the ground contact stays on the wheel's mid-plane -->
      <geometry><cylinder radius="0.033" length="0.004"/></geometry>
    </collision>
  </link>
  <joint name="caster_0_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_0_link"/>
    <origin xyz="-0.081 0.0 0.0020" rpy="0 0 0"/>
  </joint>
  <link name="caster_0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="5.760e-07" ixy="0" ixz="0" iyy="5.760e-07" iyz="0" izz="5.760e-07"/>
    </inertial>
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="scan_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_scan"/>
    <origin xyz="-0.032 0 0.162" rpy="0 0 0"/>
  </joint>
  <link name="base_scan">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.198e-05" ixy="0" ixz="0" iyy="2.198e-05" iyz="0" izz="3.063e-05"/>
    </inertial>
    <visual>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
    </collision>
  </link>
</robot>
