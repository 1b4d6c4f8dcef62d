<?xml version="1.0"?>
<!-- The right arm of an ABB YuMi (IRB 14000), written for sgim from the kinematic figures
     in yumi-kinematics.md. Collision shapes: one capsule per link from its origin to the
     next joint's origin, a box for the hand, and the torso as the base link's box. -->
<robot name="yumi_right_arm">
  <link name="yumi_body">
    <!-- Torso: x in [-0.361, 0.135], z in [0, 0.471]; y narrowed to [-0.11, 0.11] (see docs/world.md). -->
    <collision><origin xyz="-0.113 0 0.2355" rpy="0 0 0"/><geometry><box size="0.496 0.22 0.471"/></geometry></collision>
  </link>
  <link name="yumi_link_1_r">
    <collision><origin xyz="0.015 0 0.05" rpy="0 0.29145679447786693 0"/><geometry><capsule radius="0.065" length="0.1044030650891055"/></geometry></collision>
  </link>
  <link name="yumi_link_2_r">
    <collision><origin xyz="-0.015 0.086415 0" rpy="0 1.5707963267948966 1.74266480409099"/><geometry><capsule radius="0.05" length="0.17541439194091232"/></geometry></collision>
  </link>
  <link name="yumi_link_3_r">
    <collision><origin xyz="-0.02094 0 0.039365" rpy="0 0.4888755253445933 3.141592653589793"/><geometry><capsule radius="0.05" length="0.08917593453393129"/></geometry></collision>
  </link>
  <link name="yumi_link_4_r">
    <collision><origin xyz="0.02025 0.082305 0" rpy="0 1.5707963267948966 1.3295518724247708"/><geometry><capsule radius="0.048" length="0.16951903167491253"/></geometry></collision>
  </link>
  <link name="yumi_link_5_r">
    <collision><origin xyz="-0.0135 0 0.050195" rpy="0 0.2627339372999848 3.141592653589793"/><geometry><capsule radius="0.042" length="0.10395745331624856"/></geometry></collision>
  </link>
  <link name="yumi_link_6_r">
    <collision><origin xyz="0.0135 0.0145 0" rpy="0 1.5707963267948966 0.8210972760767723"/><geometry><capsule radius="0.035" length="0.0396232255123179"/></geometry></collision>
  </link>
  <link name="yumi_link_7_r">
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
