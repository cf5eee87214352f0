<?xml  ve00 --<inertia ixx="0.00149" ixy="0" ixz="0" iyy="0.00143" iyz="0" izz="0.000215"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.035 0.2"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.2" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <link name="LF_SHANK">
    <inertial>
      <origin xyz="0 0 -0.084" rpy="0 0 0"/>
      <mass value="0.32"/>
      <inertia ixx="0.00112" ixy="0" ixz="0" iyy="0.00124" iyz="0" izz="0.0002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.014" length="0.235"/></geometry>
      <material name="silver"/>
    </visual>
  </link>
  <link name="LF_FOOT">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="LF_HAA" type="revolute">
    <parent link="base"/>
    <child link="LF_HIP"/>
    <origin xyz="0.2525 0.185 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.5" effort="30" velocity="10"/>
  </joint>
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP"/>
    <child link="LF_THIGH"/>
    <origin xyz="0 0 -0.0685" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.29" effort="30" velocity="10"/>
  </joint>
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH"/>
    <child link="LF_SHANK"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.46" upper="-0.1" effort="30" velocity="10"/>
  </joint>
  <joint name="LF_FOOT_FIXED" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_FOOT"/>
    <origin xyz="0 0 -0.235" rpy="0 0 0"/>
  </joint>
  <link name="RF_HIP">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.009275" ixy="0" ixz="0" iyy="0.003035" iyz="0" izz="0.00721"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.045" length="0.09"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.0685" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.05" length="0.08"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <link name="RF_THIGH">
    <inertial>
      <origin xyz="0 0 -0.148" rpy="0 0 0"/>
      <mass value="0.31"/>
      <inertia ixx="0.00149" ixy="0" ixz="0" iyy="0.00143" iyz="0" izz="0.000215"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.04 0.035 0.2"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.2" rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.03" length="0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <link name="RF_SHANK">
    <inertial>
      <origin xyz="0 0 -0.084" rpy="0 0 0"/>
      <mass value="0.32"/>
      <inertia ixx="0.00112" ixy="0" ixz="0" iyy="0.00124" iyz="0" izz="0.0002"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.1175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.014" length="0.235"/></geometry>
      <material name="silver"/>
    </visual>
  </link>
  <link name="RF_FOOT">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="RF_HAA" type="revolute">
    <parent link="base"/>
    <child link="RF_HIP"/>
    <origin xyz="0.2525 -0.185 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.4" effort="30" velocity="10"/>
  </joint>
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP"/>
    <child link="RF_THIGH"/>
    <origin xyz="0 0 -0.0685" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.29" effort="30" velocity="10"/>
  </joint>
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH"/>
    <child link="RF_SHANK"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.46" upper="-0.1" effort="30" velocity="10"/>
  </joint>
  <joint name="RF_FOOT_FIXED" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_FOOT"/>
    <origin xyz="0 0 -0.235" rpy="0 0 0"/>
  </joint>
  <link name="LH_HIP">
    <inertial>
      <origin xyz="0 0 -0.055" rpy="0 0 0"/>
      <mass value="1.8"/>
      <in>
obot-›¡ı√