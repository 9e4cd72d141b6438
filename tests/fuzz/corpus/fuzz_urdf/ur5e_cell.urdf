<?xml version="1.0"?>
<!-- The busboy cell with a UR5E: written by resources/make_cell_description.py. Table frame at the centre of the table top, z up. -->
<robot name="busboy_cell_ur5e">
  <link name="table">
    <visual><geometry><mesh filename="package://busboy/meshes/cell/table.obj"/></geometry><material name="table_white"><color rgba="0.96 0.96 0.96 1"/></material></visual>
  </link>
  <link name="floor">
    <visual><geometry><mesh filename="package://busboy/meshes/cell/floor.obj"/></geometry><material name="floor_grey"><color rgba="0.55 0.55 0.52 1"/></material></visual>
  </link>
  <joint name="table_to_floor" type="fixed">
    <parent link="table"/><child link="floor"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="bin">
    <visual><geometry><mesh filename="package://busboy/meshes/cell/bin.obj"/></geometry><material name="bin_grey"><color rgba="0.35 0.35 0.38 1"/></material></visual>
  </link>
  <joint name="table_to_bin" type="fixed">
    <parent link="table"/><child link="bin"/>
    <origin xyz="0.6 -0.2 0" rpy="0 0 0"/>
  </joint>
  <link name="camera_link">
    <visual><geometry><mesh filename="package://busboy/meshes/cell/d455.obj"/></geometry><material name="camera_grey"><color rgba="0.2 0.2 0.22 1"/></material></visual>
  </link>
  <joint name="table_to_camera" type="fixed">
    <parent link="table"/><child link="camera_link"/>
    <origin xyz="0 0 0.83" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="base_link">
    <visual><geometry><mesh filename="package://busboy/meshes/ur5e/base_link.obj"/></geometry><material name="ur_grey"><color rgba="0.75 0.77 0.80 1"/></material></visual>
  </link>
  <link name="shoulder_link">
    <visual><geometry><mesh filename="package://busboy/meshes/ur5e/shoulder_link.obj"/></geometry><material name="ur_blue"><color rgba="0.30 0.52 0.78 1"/></material></visual>
  </link>
  <link name="upper_arm_link">
    <visual><geometry><mesh filename="package://busboy/meshes/ur5e/upper_arm_link.obj"/></geometry><material name="ur_grey"><color rgba="0.75 0.77 0.80 1"/></material></visual>
  </link>
  <link name="forearm_link">
    <visual><geometry><mesh filename="package://busboy/meshes/ur5e/forearm_link.obj"/></geometry><material name="ur_grey"><color rgba="0.75 0.77 0.80 1"/></material></visual>
  </link>
  <link name="wrist_1_link">
    <visual><geometry><mesh filename="package://busboy/meshes/ur5e/wrist_1_link.obj"/></geometry><material name="ur_blue"><color rgba="0.30 0.52 0.78 1"/></material></visual>
  </link>
  <link name="wrist_2_link">
    <visual><geometry><mesh filename="package://busboy/meshes/ur5e/wrist_2_link.obj"/></geometry><material name="ur_grey"><color rgba="0.75 0.77 0.80 1"/></material></visual>
  </link>
  <link name="wrist_3_link">
    <visual><geometry><mesh filename="package://busboy/meshes/ur5e/wrist_3_link.obj"/></geometry><material name="ur_grey"><color rgba="0.75 0.77 0.80 1"/></material></visual>
  </link>
  <joint name="table_to_base" type="fixed">
    <parent link="table"/><child link="base_link"/>
    <origin xyz="0 -0.44 0" rpy="0 0 0"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.1625" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0 0.1333" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.0997" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="flange"/>
  <joint name="wrist_3_to_flange" type="fixed">
    <parent link="wrist_3_link"/><child link="flange"/>
    <origin xyz="0 0 0.0996" rpy="0 0 0"/>
  </joint>
  <link name="gripper_base">
    <visual><geometry><mesh filename="package://busboy/meshes/robotiq_2f85/base.obj"/></geometry><material name="robotiq_black"><color rgba="0.12 0.12 0.12 1"/></material></visual>
  </link>
  <joint name="flange_to_gripper" type="fixed">
    <parent link="flange"/><child link="gripper_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="left_finger">
    <visual><geometry><mesh filename="package://busboy/meshes/robotiq_2f85/finger.obj"/></geometry><material name="robotiq_black"><color rgba="0.12 0.12 0.12 1"/></material></visual>
  </link>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="gripper_base"/><child link="left_finger"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.0425" velocity="0.075" effort="235"/>
  </joint>
  <link name="right_finger">
    <visual><geometry><mesh filename="package://busboy/meshes/robotiq_2f85/finger.obj"/></geometry><material name="robotiq_black"><color rgba="0.12 0.12 0.12 1"/></material></visual>
  </link>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="gripper_base"/><child link="right_finger"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.0425" velocity="0.075" effort="235"/>
  </joint>
  <link name="tcp"/>
  <joint name="flange_to_tcp" type="fixed">
    <parent link="flange"/><child link="tcp"/>
    <origin xyz="0 0 0.16" rpy="0 0 0"/>
  </joint>
</robot>
