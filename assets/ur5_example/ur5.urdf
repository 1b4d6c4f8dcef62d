<?xml version="1.0"?>
<!-- A UR5 written for sgim's "your own arm" example from the kinematic figures Universal
     Robots publishes for the UR5 (DH parameters d1 = 0.089159, a2 = -0.425, a3 = -0.39225,
     d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 m; joint ranges +-2 pi; joint speeds 180 deg/s),
     laid out in the frames ROS descriptions use (0.13585 - 0.1197 + 0.093 = d4). It is not
     the vendor's file: every collision shape is a box (the base a 16-sided prism) written as a binary STL mesh
     (tests/ur5_example.rs writes them and checks the committed ones), found through
     package:// names and the scenario's package_paths. -->
<robot name="ur5_example">
  <link name="base_link">
    <collision><origin xyz="0 0 0.043" rpy="0 0 0"/><geometry><mesh filename="package://ur5_example/meshes/base.stl"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <collision><origin xyz="0 0.02 0" rpy="0 0 0"/><geometry><mesh filename="package://ur5_example/meshes/shoulder.stl"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <collision><origin xyz="0 0 0.2125" rpy="0 0 0"/><geometry><mesh filename="package://ur5_example/meshes/upper_arm.stl"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <collision><origin xyz="0 0 0.196" rpy="0 0 0"/><geometry><mesh filename="package://ur5_example/meshes/forearm.stl"/></geometry></collision>
  </link>
  <link name="wrist_1_link">
    <collision><origin xyz="0 0.045 0" rpy="0 0 0"/><geometry><mesh filename="package://ur5_example/meshes/wrist_1.stl"/></geometry></collision>
  </link>
  <link name="wrist_2_link">
    <collision><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><mesh filename="package://ur5_example/meshes/wrist_2.stl"/></geometry></collision>
  </link>
  <link name="wrist_3_link">
    <collision><origin xyz="0 0.05 0" rpy="0 0 0"/><geometry><mesh filename="package://ur5_example/meshes/wrist_3.stl"/></geometry></collision>
  </link>
  <link name="tool0"/>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14159"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14159"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14159"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14159"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0.093 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14159"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.14159"/>
  </joint>
  <joint name="tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
</robot>
