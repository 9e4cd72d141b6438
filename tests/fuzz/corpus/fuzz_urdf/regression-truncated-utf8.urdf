<?xml version="1.0"?>
<!-- The busboy cell with a UR5E: written by resources/make_cell_description.py. Table frame at the centre of the table top, z up. -->
<robot name="busboy_cell_ur5e">
  <link name="table">
    <visual><geometry><mesh filename="package://busboy/meshes/cell/table.obj"/><?xml version="1.0"?>
<!-- Test fixture: a UR5 in the form of the official ur_description URDF (xacro output):
     joint origins not in DH form, base_link turned half a turn against the DH base, "flange"
     with x out of the flange, "tool0" with z out of it. Written for busboy from the published
     DH parameters and mesh offsets. -->
<robot name="ur5">
  <link name="world"/>
  <joint name="base_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link"/>
  <link name="base_link_inertia">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5/visual/base.dae"/></geometry>
      <material name="LightGrey"><color rgba="0.7 0.7 0.7 1.0"/></material>
    </visual>
  </link>
  <link name="shoulder_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5/visual/shoulder.dae"/></geometry>
      <material name="LightGrey"><color rgba="ÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚÚ</gÚ