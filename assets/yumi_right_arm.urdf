<?xml version="1.0"?>
<!-- The right arm of an ABB YuMi (IRB 14000), written for sgim from the kinematic figures
     in yumi-kinematics.md. The robot stands on the work surface z = -0.10 of yumi_body.
     Collision shapes are boxes fitted to the public coarse meshes (their bounding boxes in
     each link's frame, yumi-kinematics.md); link 2 is two boxes, the half at the shoulder
     and the far half, so that the far half can be tested against the torso. The torso is
     the four boxes of the body mesh by height. The hand is the box of the figures. -->
<robot name="yumi_right_arm">
  <link name="yumi_body">
    <collision name="foot_plate"><origin xyz="-0.1125 0 -0.025" rpy="0 0 0"/><geometry><box size="0.495 0.4 0.15"/></geometry></collision>
    <collision name="plate_top"><origin xyz="-0.1595 0 0.075" rpy="0 0 0"/><geometry><box size="0.401 0.4 0.05"/></geometry></collision>
    <collision name="column"><origin xyz="-0.24 0 0.2" rpy="0 0 0"/><geometry><box size="0.24 0.23 0.2"/></geometry></collision>
    <collision name="upper_body"><origin xyz="-0.135 0 0.3855" rpy="0 0 0"/><geometry><box size="0.45 0.26 0.171"/></geometry></collision>
  </link>
  <link name="yumi_link_1_r">
    <collision><origin xyz="0.009 -0.008 0.0745" rpy="0 0 0"/><geometry><box size="0.14 0.14 0.149"/></geometry></collision>
  </link>
  <link name="yumi_link_2_r">
    <collision name="shoulder_half"><origin xyz="-0.0185 0.00725 -0.012" rpy="0 0 0"/><geometry><box size="0.133 0.1105 0.132"/></geometry></collision>
    <collision name="far_half"><origin xyz="-0.03 0.105 -0.012" rpy="1.5707963267948966 0 0"/><geometry><capsule radius="0.055" length="0.03"/></geometry></collision>
  </link>
  <link name="yumi_link_3_r">
    <collision><origin xyz="-0.0215 -0.016 0.0635" rpy="0 0 0"/><geometry><box size="0.137 0.126 0.127"/></geometry></collision>
  </link>
  <link name="yumi_link_4_r">
    <collision name="elbow"><origin xyz="0 0 -0.015" rpy="0 0 0"/><geometry><capsule radius="0.048" length="0.03"/></geometry></collision>
    <collision name="forearm"><origin xyz="0.0185 0.1065 0" rpy="0 0 0"/><geometry><box size="0.133 0.117 0.096"/></geometry></collision>
  </link>
  <link name="yumi_link_5_r">
    <collision><origin xyz="-0.009 -0.0145 0.066" rpy="0 0 0"/><geometry><box size="0.1 0.111 0.132"/></geometry></collision>
  </link>
  <link name="yumi_link_6_r">
    <collision><origin xyz="0.017 -0.0165 -0.02" rpy="0 0 0"/><geometry><box size="0.102 0.099 0.094"/></geometry></collision>
  </link>
  <link name="yumi_link_7_r">
    <collision><origin xyz="0 0 0.001" rpy="0 0 0"/><geometry><box size="0.064 0.064 0.024"/></geometry></collision>
  </link>
  <link name="yumi_hand_r">
    <collision><origin xyz="0 0 0.047" rpy="0 0 0"/><geometry><box size="0.084 0.07 0.094"/></geometry></collision>
  </link>
  <joint name="yumi_joint_1_r" type="revolute">
    <parent link="yumi_body"/><child link="yumi_link_1_r"/>
    <origin xyz="0.05355 -0.0725 0.41492" rpy="-0.9795 -0.5682 -2.3155"/><axis xyz="0 0 1"/>
    <limit lower="-2.94088" upper="2.94088" effort="300" velocity="3.1416"/>
  </joint>
  <joint name="yumi_joint_2_r" type="revolute">
    <parent link="yumi_link_1_r"/><child link="yumi_link_2_r"/>
    <origin xyz="0.03 0 0.1" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.50455" upper="0.75922" effort="300" velocity="3.1416"/>
  </joint>
  <joint name="yumi_joint_7_r" type="revolute">
    <parent link="yumi_link_2_r"/><child link="yumi_link_3_r"/>
    <origin xyz="-0.03 0.17283 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.94088" upper="2.94088" effort="300" velocity="3.1416"/>
  </joint>
  <joint name="yumi_joint_3_r" type="revolute">
    <parent link="yumi_link_3_r"/><child link="yumi_link_4_r"/>
    <origin xyz="-0.04188 0 0.07873" rpy="1.5707963267948966 -1.5707963267948966 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.15548" upper="1.39626" effort="300" velocity="3.1416"/>
  </joint>
  <joint name="yumi_joint_4_r" type="revolute">
    <parent link="yumi_link_4_r"/><child link="yumi_link_5_r"/>
    <origin xyz="0.0405 0.16461 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-5.06145" upper="5.06145" effort="300" velocity="6.9813"/>
  </joint>
  <joint name="yumi_joint_5_r" type="revolute">
    <parent link="yumi_link_5_r"/><child link="yumi_link_6_r"/>
    <origin xyz="-0.027 0 0.10039" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.53589" upper="2.40855" effort="300" velocity="6.9813"/>
  </joint>
  <joint name="yumi_joint_6_r" type="revolute">
    <parent link="yumi_link_6_r"/><child link="yumi_link_7_r"/>
    <origin xyz="0.027 0.029 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.9968" upper="3.9968" effort="300" velocity="6.9813"/>
  </joint>
  <joint name="yumi_joint_hand_r" type="fixed">
    <parent link="yumi_link_7_r"/><child link="yumi_hand_r"/>
    <origin xyz="0 0 0.007" rpy="0 0 3.141592653589793"/>
  </joint>
</robot>
