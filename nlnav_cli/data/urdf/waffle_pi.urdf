<?xml version="1.0"?>
<!-- Turtlebot3 Waffle Pi (about 1.8 kg; footprint 0.281 x 0.306 m), written for nlnav from the ROBOTIS spec sheet.
     Frames as in turtlebot3_description: base_footprint on the ground under the wheel axle,
     base_link 0.010 m above it, the body and the LDS-01 (base_scan) behind the axle.
     The wheels (radius 0.033 m, width 0.018 m) turn about +y: a positive joint velocity drives forward.
     A wheel touches the ground with a thin tread on its mid-plane (a full-width cylinder would
     touch at one rim and shift the rolling line); its full width is a box on base_link. -->
<robot name="turtlebot3_waffle_pi">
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
      <origin xyz="-0.064 0 0.0470" rpy="0 0 0"/>
      <mass value="1.49"/>
      <inertia ixx="9.883e-03" ixy="0" ixz="0" iyy="1.090e-02" iyz="0" izz="1.859e-02"/>
    </inertial>
    <visual>
      <origin xyz="-0.064 0 0.0470" rpy="0 0 0"/>
      <geometry><box size="0.281 0.266 0.094"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.064 0 0.0470" rpy="0 0 0"/>
      <geometry><box size="0.281 0.266 0.094"/></geometry>
    </collision>
    <collision>
      <!-- the left wheel's full 18 mm width, clear of the ground: what touches a wall -->
      <origin xyz="0 0.1435 0.029" rpy="0 0 0"/>
      <geometry><box size="0.066 0.018 0.054"/></geometry>
    </collision>
    <collision>
      <!-- the right wheel's full 18 mm width, clear of the ground: what touches a wall -->
      <origin xyz="0 -0.1435 0.029" rpy="0 0 0"/>
      <geometry><box size="0.066 0.018 0.054"/></geometry>
    </collision>
  </link>
  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.1435 0.023" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_left_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="3.591e-05" ixy="0" ixz="0" iyy="3.591e-05" iyz="0" izz="6.534e-05"/>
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
    <origin xyz="0 -0.1435 0.023" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_right_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="3.591e-05" ixy="0" ixz="0" iyy="3.591e-05" iyz="0" izz="6.534e-05"/>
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
    <origin xyz="-0.177 0.064 0.0020" rpy="0 0 0"/>
  </joint>
  <link name="caster_0_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="2.880e-07" ixy="0" ixz="0" iyy="2.880e-07" iyz="0" izz="2.880e-07"/>
    </inertial>
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="caster_1_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_1_link"/>
    <origin xyz="-0.177 -0.064 0.0020" rpy="0 0 0"/>
  </joint>
  <link name="caster_1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="2.880e-07" ixy="0" ixz="0" iyy="2.880e-07" iyz="0" izz="2.880e-07"/>
    </inertial>
    <collision>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
  </link>
  <joint name="scan_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_scan"/>
    <origin xyz="-0.064 0 0.112" rpy="0 0 0"/>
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
