<?xml version="1.0"?>
<!-- The semmem project's ABB YuMi (IRB 14000), written by semmem.sim.yumi_model. -->
<robot name="yumi">
  <link name="yumi_body">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="19.9"/><inertia ixx="0.289213" ixy="0" ixz="0" iyy="0.193693" iyz="0" izz="0.435147"/></inertial>
    <visual><origin xyz="-0.04 0 0.06" rpy="0 0 0"/><geometry><box size="0.32 0.4 0.12"/></geometry><material name="body"><color rgba="0.85 0.85 0.85 1"/></material></visual>
    <collision><origin xyz="-0.04 0 0.06" rpy="0 0 0"/><geometry><box size="0.32 0.4 0.12"/></geometry></collision>
  </link>
  <joint name="yumi_torso_joint" type="fixed"><parent link="yumi_body"/><child link="yumi_torso"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>
  <link name="yumi_torso">
    <inertial><origin xyz="-0.08 0 0.295" rpy="0 0 0"/><mass value="7.6"/><inertia ixx="0.102917" ixy="0" ixz="0" iyy="0.102917" iyz="0" izz="0.0506667"/></inertial>
    <visual><origin xyz="-0.08 0 0.295" rpy="0 0 0"/><geometry><box size="0.2 0.2 0.35"/></geometry><material name="body"><color rgba="0.85 0.85 0.85 1"/></material></visual>
    <collision><origin xyz="-0.08 0 0.295" rpy="0 0 0"/><geometry><box size="0.2 0.2 0.35"/></geometry></collision>
  </link>
  <joint name="yumi_joint_1_r" type="revolute">
    <parent link="yumi_body"/><child link="yumi_link_1_r"/>
    <origin xyz="0.05355 -0.0725 0.41492" rpy="-0.9795 -0.5682 -2.3155"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-2.94087978961" upper="2.94087978961" velocity="3.14159265359"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_1_r">
    <inertial><origin xyz="0.015 0 0.05" rpy="-0.2914567945 -0 -1.570796327"/><mass value="1.2"/><inertia ixx="0.0016975" ixy="0" ixz="0" iyy="0.0016975" iyz="0" izz="0.001215"/></inertial>
    <visual><origin xyz="0.015 0 0.05" rpy="-0.2914567945 -0 -1.570796327"/><geometry><cylinder radius="0.045" length="0.104403"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="0.015 0 0.05" rpy="-0.2914567945 -0 -1.570796327"/><geometry><cylinder radius="0.045" length="0.104403"/></geometry></collision>
  </link>
  <joint name="yumi_joint_2_r" type="revolute">
    <parent link="yumi_link_1_r"/><child link="yumi_link_2_r"/>
    <origin xyz="0.03 0 0.1" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-2.50454747661" upper="0.759218224618" velocity="3.14159265359"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_2_r">
    <inertial><origin xyz="-0.015 0.086415 0" rpy="0 -1.570796327 -1.398927849"/><mass value="1.0"/><inertia ixx="0.00296418" ixy="0" ixz="0" iyy="0.00296418" iyz="0" izz="0.0008"/></inertial>
    <visual><origin xyz="-0.015 0.086415 0" rpy="0 -1.570796327 -1.398927849"/><geometry><cylinder radius="0.04" length="0.175414"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="-0.015 0.086415 0" rpy="0 -1.570796327 -1.398927849"/><geometry><cylinder radius="0.04" length="0.175414"/></geometry></collision>
  </link>
  <joint name="yumi_joint_7_r" type="revolute">
    <parent link="yumi_link_2_r"/><child link="yumi_link_3_r"/>
    <origin xyz="-0.03 0.17283 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-2.94087978961" upper="2.94087978961" velocity="3.14159265359"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_3_r">
    <inertial><origin xyz="-0.02094 0 0.039365" rpy="0.4888755253 -0 -1.570796327"/><mass value="0.9"/><inertia ixx="0.000956426" ixy="0" ixz="0" iyy="0.000956426" iyz="0" izz="0.00072"/></inertial>
    <visual><origin xyz="-0.02094 0 0.039365" rpy="0.4888755253 -0 -1.570796327"/><geometry><cylinder radius="0.04" length="0.0891759"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="-0.02094 0 0.039365" rpy="0.4888755253 -0 -1.570796327"/><geometry><cylinder radius="0.04" length="0.0891759"/></geometry></collision>
  </link>
  <joint name="yumi_joint_3_r" type="revolute">
    <parent link="yumi_link_3_r"/><child link="yumi_link_4_r"/>
    <origin xyz="-0.04188 0 0.07873" rpy="1.570796327 -1.570796327 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-2.15548162621" upper="1.3962634016" velocity="3.14159265359"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_4_r">
    <inertial><origin xyz="0.02025 0.082305 0" rpy="0 -1.570796327 -1.812040781"/><mass value="0.8"/><inertia ixx="0.00216078" ixy="0" ixz="0" iyy="0.00216078" iyz="0" izz="0.00049"/></inertial>
    <visual><origin xyz="0.02025 0.082305 0" rpy="0 -1.570796327 -1.812040781"/><geometry><cylinder radius="0.035" length="0.169519"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="0.02025 0.082305 0" rpy="0 -1.570796327 -1.812040781"/><geometry><cylinder radius="0.035" length="0.169519"/></geometry></collision>
  </link>
  <joint name="yumi_joint_4_r" type="revolute">
    <parent link="yumi_link_4_r"/><child link="yumi_link_5_r"/>
    <origin xyz="0.0405 0.16461 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-5.06145483078" upper="5.06145483078" velocity="6.98131700798"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_5_r">
    <inertial><origin xyz="-0.0135 0 0.050195" rpy="0.2627339373 -0 -1.570796327"/><mass value="0.5"/><inertia ixx="0.000603423" ixy="0" ixz="0" iyy="0.000603423" iyz="0" izz="0.00030625"/></inertial>
    <visual><origin xyz="-0.0135 0 0.050195" rpy="0.2627339373 -0 -1.570796327"/><geometry><cylinder radius="0.035" length="0.103957"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="-0.0135 0 0.050195" rpy="0.2627339373 -0 -1.570796327"/><geometry><cylinder radius="0.035" length="0.103957"/></geometry></collision>
  </link>
  <joint name="yumi_joint_5_r" type="revolute">
    <parent link="yumi_link_5_r"/><child link="yumi_link_6_r"/>
    <origin xyz="-0.027 0 0.10039" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-1.53588974176" upper="2.40855436775" velocity="6.98131700798"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_6_r">
    <inertial><origin xyz="0.0135 0.0145 0" rpy="0 -1.570796327 -2.320495378"/><mass value="0.4"/><inertia ixx="0.000142333" ixy="0" ixz="0" iyy="0.000142333" iyz="0" izz="0.00018"/></inertial>
    <visual><origin xyz="0.0135 0.0145 0" rpy="0 -1.570796327 -2.320495378"/><geometry><cylinder radius="0.03" length="0.0396232"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="0.0135 0.0145 0" rpy="0 -1.570796327 -2.320495378"/><geometry><cylinder radius="0.03" length="0.0396232"/></geometry></collision>
  </link>
  <joint name="yumi_joint_6_r" type="revolute">
    <parent link="yumi_link_6_r"/><child link="yumi_link_7_r"/>
    <origin xyz="0.027 0.029 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-3.99680398707" upper="3.99680398707" velocity="6.98131700798"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_7_r">
    <inertial><origin xyz="0 0 0.0035" rpy="-0 -0 -1.570796327"/><mass value="0.2"/><inertia ixx="4.58167e-05" ixy="0" ixz="0" iyy="4.58167e-05" iyz="0" izz="9e-05"/></inertial>
    <visual><origin xyz="0 0 0.0035" rpy="-0 -0 -1.570796327"/><geometry><cylinder radius="0.03" length="0.007"/></geometry><material name="gripper"><color rgba="0.35 0.35 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 0.0035" rpy="-0 -0 -1.570796327"/><geometry><cylinder radius="0.03" length="0.007"/></geometry></collision>
  </link>
  <joint name="yumi_link_7_r_joint" type="fixed">
    <parent link="yumi_link_7_r"/><child link="gripper_r_base"/>
    <origin xyz="0 0 0.007" rpy="0 0 3.141592654"/>
  </joint>
  <link name="gripper_r_base">
    <inertial><origin xyz="0 0 0.0375" rpy="0 0 0"/><mass value="0.23"/><inertia ixx="0.000131292" ixy="0" ixz="0" iyy="0.000201729" iyz="0" izz="0.000117396"/></inertial>
    <visual><origin xyz="0 0 0.0375" rpy="0 0 0"/><geometry><box size="0.07 0.035 0.075"/></geometry><material name="gripper"><color rgba="0.35 0.35 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 0.0375" rpy="0 0 0"/><geometry><box size="0.07 0.035 0.075"/></geometry></collision>
  </link>
  <joint name="gripper_r_joint" type="prismatic">
    <parent link="gripper_r_base"/><child link="gripper_r_finger_r"/>
    <origin xyz="0 -0.0065 0.0837" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit effort="20.0" lower="0" upper="0.025" velocity="0.05"/>
  </joint>
  <link name="gripper_r_finger_r">
    <inertial><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1.8075e-06" ixy="0" ixz="0" iyy="1.70833e-06" iyz="0" izz="1.40833e-07"/></inertial>
    <visual><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><geometry><box size="0.005 0.012 0.045"/></geometry><material name="finger"><color rgba="0.2 0.3 0.7 1"/></material></visual>
    <collision><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><geometry><box size="0.005 0.012 0.045"/></geometry></collision>
  </link>
  <joint name="gripper_r_joint_m" type="prismatic">
    <parent link="gripper_r_base"/><child link="gripper_r_finger_l"/>
    <origin xyz="0 0.0065 0.0837" rpy="0 0 3.141592654"/>
    <axis xyz="-1 0 0"/>
    <limit effort="20.0" lower="0" upper="0.025" velocity="0.05"/>
  </joint>
  <link name="gripper_r_finger_l">
    <inertial><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1.8075e-06" ixy="0" ixz="0" iyy="1.70833e-06" iyz="0" izz="1.40833e-07"/></inertial>
    <visual><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><geometry><box size="0.005 0.012 0.045"/></geometry><material name="finger"><color rgba="0.2 0.3 0.7 1"/></material></visual>
    <collision><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><geometry><box size="0.005 0.012 0.045"/></geometry></collision>
  </link>
  <joint name="gripper_r_tcp_joint" type="fixed">
    <parent link="gripper_r_base"/><child link="gripper_r_tcp"/>
    <origin xyz="0 0 0.1287" rpy="0 0 0"/>
  </joint>
  <link name="gripper_r_tcp"><inertial><origin xyz="0 0 0"/><mass value="0.001"/><inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/></inertial></link>
  <joint name="yumi_joint_1_l" type="revolute">
    <parent link="yumi_body"/><child link="yumi_link_1_l"/>
    <origin xyz="0.05355 0.0725 0.41492" rpy="0.9781 -0.5716 2.318"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-2.94087978961" upper="2.94087978961" velocity="3.14159265359"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_1_l">
    <inertial><origin xyz="0.015 0 0.05" rpy="-0.2914567945 -0 -1.570796327"/><mass value="1.2"/><inertia ixx="0.0016975" ixy="0" ixz="0" iyy="0.0016975" iyz="0" izz="0.001215"/></inertial>
    <visual><origin xyz="0.015 0 0.05" rpy="-0.2914567945 -0 -1.570796327"/><geometry><cylinder radius="0.045" length="0.104403"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="0.015 0 0.05" rpy="-0.2914567945 -0 -1.570796327"/><geometry><cylinder radius="0.045" length="0.104403"/></geometry></collision>
  </link>
  <joint name="yumi_joint_2_l" type="revolute">
    <parent link="yumi_link_1_l"/><child link="yumi_link_2_l"/>
    <origin xyz="0.03 0 0.1" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-2.50454747661" upper="0.759218224618" velocity="3.14159265359"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_2_l">
    <inertial><origin xyz="-0.015 0.086415 0" rpy="0 -1.570796327 -1.398927849"/><mass value="1.0"/><inertia ixx="0.00296418" ixy="0" ixz="0" iyy="0.00296418" iyz="0" izz="0.0008"/></inertial>
    <visual><origin xyz="-0.015 0.086415 0" rpy="0 -1.570796327 -1.398927849"/><geometry><cylinder radius="0.04" length="0.175414"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="-0.015 0.086415 0" rpy="0 -1.570796327 -1.398927849"/><geometry><cylinder radius="0.04" length="0.175414"/></geometry></collision>
  </link>
  <joint name="yumi_joint_7_l" type="revolute">
    <parent link="yumi_link_2_l"/><child link="yumi_link_3_l"/>
    <origin xyz="-0.03 0.17283 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-2.94087978961" upper="2.94087978961" velocity="3.14159265359"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_3_l">
    <inertial><origin xyz="-0.02094 0 0.039365" rpy="0.4888755253 -0 -1.570796327"/><mass value="0.9"/><inertia ixx="0.000956426" ixy="0" ixz="0" iyy="0.000956426" iyz="0" izz="0.00072"/></inertial>
    <visual><origin xyz="-0.02094 0 0.039365" rpy="0.4888755253 -0 -1.570796327"/><geometry><cylinder radius="0.04" length="0.0891759"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="-0.02094 0 0.039365" rpy="0.4888755253 -0 -1.570796327"/><geometry><cylinder radius="0.04" length="0.0891759"/></geometry></collision>
  </link>
  <joint name="yumi_joint_3_l" type="revolute">
    <parent link="yumi_link_3_l"/><child link="yumi_link_4_l"/>
    <origin xyz="-0.04188 0 0.07873" rpy="1.570796327 -1.570796327 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-2.15548162621" upper="1.3962634016" velocity="3.14159265359"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_4_l">
    <inertial><origin xyz="0.02025 0.082305 0" rpy="0 -1.570796327 -1.812040781"/><mass value="0.8"/><inertia ixx="0.00216078" ixy="0" ixz="0" iyy="0.00216078" iyz="0" izz="0.00049"/></inertial>
    <visual><origin xyz="0.02025 0.082305 0" rpy="0 -1.570796327 -1.812040781"/><geometry><cylinder radius="0.035" length="0.169519"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="0.02025 0.082305 0" rpy="0 -1.570796327 -1.812040781"/><geometry><cylinder radius="0.035" length="0.169519"/></geometry></collision>
  </link>
  <joint name="yumi_joint_4_l" type="revolute">
    <parent link="yumi_link_4_l"/><child link="yumi_link_5_l"/>
    <origin xyz="0.0405 0.16461 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-5.06145483078" upper="5.06145483078" velocity="6.98131700798"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_5_l">
    <inertial><origin xyz="-0.0135 0 0.050195" rpy="0.2627339373 -0 -1.570796327"/><mass value="0.5"/><inertia ixx="0.000603423" ixy="0" ixz="0" iyy="0.000603423" iyz="0" izz="0.00030625"/></inertial>
    <visual><origin xyz="-0.0135 0 0.050195" rpy="0.2627339373 -0 -1.570796327"/><geometry><cylinder radius="0.035" length="0.103957"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="-0.0135 0 0.050195" rpy="0.2627339373 -0 -1.570796327"/><geometry><cylinder radius="0.035" length="0.103957"/></geometry></collision>
  </link>
  <joint name="yumi_joint_5_l" type="revolute">
    <parent link="yumi_link_5_l"/><child link="yumi_link_6_l"/>
    <origin xyz="-0.027 0 0.10039" rpy="1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-1.53588974176" upper="2.40855436775" velocity="6.98131700798"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_6_l">
    <inertial><origin xyz="0.0135 0.0145 0" rpy="0 -1.570796327 -2.320495378"/><mass value="0.4"/><inertia ixx="0.000142333" ixy="0" ixz="0" iyy="0.000142333" iyz="0" izz="0.00018"/></inertial>
    <visual><origin xyz="0.0135 0.0145 0" rpy="0 -1.570796327 -2.320495378"/><geometry><cylinder radius="0.03" length="0.0396232"/></geometry><material name="arm"><color rgba="0.92 0.92 0.92 1"/></material></visual>
    <collision><origin xyz="0.0135 0.0145 0" rpy="0 -1.570796327 -2.320495378"/><geometry><cylinder radius="0.03" length="0.0396232"/></geometry></collision>
  </link>
  <joint name="yumi_joint_6_l" type="revolute">
    <parent link="yumi_link_6_l"/><child link="yumi_link_7_l"/>
    <origin xyz="0.027 0.029 0" rpy="-1.570796327 0 0"/><axis xyz="0 0 1"/>
    <limit effort="100.0" lower="-3.99680398707" upper="3.99680398707" velocity="6.98131700798"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="yumi_link_7_l">
    <inertial><origin xyz="0 0 0.0035" rpy="-0 -0 -1.570796327"/><mass value="0.2"/><inertia ixx="4.58167e-05" ixy="0" ixz="0" iyy="4.58167e-05" iyz="0" izz="9e-05"/></inertial>
    <visual><origin xyz="0 0 0.0035" rpy="-0 -0 -1.570796327"/><geometry><cylinder radius="0.03" length="0.007"/></geometry><material name="gripper"><color rgba="0.35 0.35 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 0.0035" rpy="-0 -0 -1.570796327"/><geometry><cylinder radius="0.03" length="0.007"/></geometry></collision>
  </link>
  <joint name="yumi_link_7_l_joint" type="fixed">
    <parent link="yumi_link_7_l"/><child link="gripper_l_base"/>
    <origin xyz="0 0 0.007" rpy="0 0 3.141592654"/>
  </joint>
  <link name="gripper_l_base">
    <inertial><origin xyz="0 0 0.0375" rpy="0 0 0"/><mass value="0.23"/><inertia ixx="0.000131292" ixy="0" ixz="0" iyy="0.000201729" iyz="0" izz="0.000117396"/></inertial>
    <visual><origin xyz="0 0 0.0375" rpy="0 0 0"/><geometry><box size="0.07 0.035 0.075"/></geometry><material name="gripper"><color rgba="0.35 0.35 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 0.0375" rpy="0 0 0"/><geometry><box size="0.07 0.035 0.075"/></geometry></collision>
  </link>
  <joint name="gripper_l_joint" type="prismatic">
    <parent link="gripper_l_base"/><child link="gripper_l_finger_r"/>
    <origin xyz="0 -0.0065 0.0837" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit effort="20.0" lower="0" upper="0.025" velocity="0.05"/>
  </joint>
  <link name="gripper_l_finger_r">
    <inertial><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1.8075e-06" ixy="0" ixz="0" iyy="1.70833e-06" iyz="0" izz="1.40833e-07"/></inertial>
    <visual><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><geometry><box size="0.005 0.012 0.045"/></geometry><material name="finger"><color rgba="0.2 0.3 0.7 1"/></material></visual>
    <collision><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><geometry><box size="0.005 0.012 0.045"/></geometry></collision>
  </link>
  <joint name="gripper_l_joint_m" type="prismatic">
    <parent link="gripper_l_base"/><child link="gripper_l_finger_l"/>
    <origin xyz="0 0.0065 0.0837" rpy="0 0 3.141592654"/>
    <axis xyz="-1 0 0"/>
    <limit effort="20.0" lower="0" upper="0.025" velocity="0.05"/>
  </joint>
  <link name="gripper_l_finger_l">
    <inertial><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><mass value="0.01"/><inertia ixx="1.8075e-06" ixy="0" ixz="0" iyy="1.70833e-06" iyz="0" izz="1.40833e-07"/></inertial>
    <visual><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><geometry><box size="0.005 0.012 0.045"/></geometry><material name="finger"><color rgba="0.2 0.3 0.7 1"/></material></visual>
    <collision><origin xyz="-0.0025 0.0065 0.0225" rpy="0 0 0"/><geometry><box size="0.005 0.012 0.045"/></geometry></collision>
  </link>
  <joint name="gripper_l_tcp_joint" type="fixed">
    <parent link="gripper_l_base"/><child link="gripper_l_tcp"/>
    <origin xyz="0 0 0.1287" rpy="0 0 0"/>
  </joint>
  <link name="gripper_l_tcp"><inertial><origin xyz="0 0 0"/><mass value="0.001"/><inertia ixx="1e-9" ixy="0" ixz="0" iyy="1e-9" iyz="0" izz="1e-9"/></inertial></link>
</robot>
