<?xml version="1.0"?>
<!--
  tracked_rescue: a tracked rescue robot of the 45 kg class with four flippers.

  Frames (all x forward, y left, z up when the robot stands on flat ground):
    base_link        centre of the body, at the height of the track axles
                     (0.10 m above flat ground: the track sprocket radius)
    base_footprint   base_link projected onto flat ground
    velodyne         VLP-16 optical centre, 0.45 m above flat ground
    chassis_pad      centre of the chassis tactile pad's active area under the belly,
                     z is the pad's outward normal (pointing down)
    fl fr bl br      flippers, origin on the track axle; x points along the flipper
                     away from the body; joint axis y; angle 0 = flipper stretched out
                     horizontally, a positive angle turns the tip down (all four)
    <f>_top_pad      flipper top pad centre, z outward (up at angle 0)
    <f>_bottom_pad   flipper bottom pad centre, z outward (down at angle 0)

  Masses add up to 45 kg (body 38.17 kg, VLP-16 0.83 kg, flippers 1.5 kg each).
  See docs/robot.md for the reasoning behind every number.
-->
<robot name="tracked_rescue">

  <material name="body_grey"><color rgba="0.35 0.35 0.38 1.0"/></material>
  <material name="track_black"><color rgba="0.08 0.08 0.08 1.0"/></material>
  <material name="pad_orange"><color rgba="0.95 0.55 0.10 1.0"/></material>
  <material name="lidar_blue"><color rgba="0.20 0.35 0.80 1.0"/></material>

  <!-- Body: 0.70 m x 0.50 m over the main tracks, 0.20 m high (0.05 .. 0.25 m above ground). -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="38.17"/>
      <!-- solid box 0.70 x 0.50 x 0.20 m: m/12 (b^2 + c^2) -->
      <inertia ixx="0.9224" ixy="0" ixz="0" iyy="1.6858" iyz="0" izz="2.3538"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.50 0.34 0.20"/></geometry>
      <material name="body_grey"/>
    </visual>
    <!-- main tracks: 0.08 m wide belts around two 0.10 m sprockets, axles 0.50 m apart -->
    <visual>
      <origin xyz="0 0.21 0" rpy="0 0 0"/>
      <geometry><box size="0.50 0.08 0.20"/></geometry>
      <material name="track_black"/>
    </visual>
    <visual>
      <origin xyz="0 -0.21 0" rpy="0 0 0"/>
      <geometry><box size="0.50 0.08 0.20"/></geometry>
      <material name="track_black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.70 0.50 0.30"/></geometry>
    </collision>
  </link>

  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_footprint"/>
    <origin xyz="0 0 -0.10" rpy="0 0 0"/>
  </joint>

  <!-- Velodyne VLP-16 (103 mm diameter, 72 mm high) on a short mast, optical centre
       0.35 m above base_link = 0.45 m above flat ground. -->
  <link name="velodyne">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.83"/>
      <inertia ixx="0.000908" ixy="0" ixz="0" iyy="0.000908" iyz="0" izz="0.001105"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0516" length="0.0717"/></geometry>
      <material name="lidar_blue"/>
    </visual>
  </link>
  <joint name="velodyne_joint" type="fixed">
    <parent link="base_link"/>
    <child link="velodyne"/>
    <origin xyz="0.10 0 0.35" rpy="0 0 0"/>
  </joint>

  <!-- Chassis tactile pad: 15 x 15 contact points over 0.405 m (x) x 0.305 m (y),
       under the belly 0.06 m below base_link (0.04 m above flat ground). Rolled by pi so
       that its z axis, the outward normal, points down. -->
  <link name="chassis_pad">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.405 0.305 0.005"/></geometry>
      <material name="pad_orange"/>
    </visual>
  </link>
  <joint name="chassis_pad_joint" type="fixed">
    <parent link="base_link"/>
    <child link="chassis_pad"/>
    <origin xyz="0 0 -0.06" rpy="3.14159265358979 0 0"/>
  </joint>

  <!-- Flippers: 0.30 m from the axle to the tip, 0.08 m wide, outside the main tracks
       (centre line at y = +-0.29 m), on the front (x = +0.25 m) and rear (x = -0.25 m)
       track axles. Rear flippers are yawed by pi so that their x points backwards and a
       positive angle turns their tip down as well. -->
  <link name="fl">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0036" ixy="0" ixz="0" iyy="0.0141" iyz="0" izz="0.0121"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.30 0.08 0.15"/></geometry>
      <material name="track_black"/>
    </visual>
  </link>
  <joint name="fl_joint" type="continuous">
    <parent link="base_link"/>
    <child link="fl"/>
    <origin xyz="0.25 0.29 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="120" velocity="1.5"/>
  </joint>

  <link name="fr">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0036" ixy="0" ixz="0" iyy="0.0141" iyz="0" izz="0.0121"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.30 0.08 0.15"/></geometry>
      <material name="track_black"/>
    </visual>
  </link>
  <joint name="fr_joint" type="continuous">
    <parent link="base_link"/>
    <child link="fr"/>
    <origin xyz="0.25 -0.29 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="120" velocity="1.5"/>
  </joint>

  <link name="bl">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0036" ixy="0" ixz="0" iyy="0.0141" iyz="0" izz="0.0121"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.30 0.08 0.15"/></geometry>
      <material name="track_black"/>
    </visual>
  </link>
  <joint name="bl_joint" type="continuous">
    <parent link="base_link"/>
    <child link="bl"/>
    <origin xyz="-0.25 0.29 0" rpy="0 0 3.14159265358979"/>
    <axis xyz="0 1 0"/>
    <limit effort="120" velocity="1.5"/>
  </joint>

  <link name="br">
    <inertial>
      <origin xyz="0.12 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0036" ixy="0" ixz="0" iyy="0.0141" iyz="0" izz="0.0121"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.30 0.08 0.15"/></geometry>
      <material name="track_black"/>
    </visual>
  </link>
  <joint name="br_joint" type="continuous">
    <parent link="base_link"/>
    <child link="br"/>
    <origin xyz="-0.25 -0.29 0" rpy="0 0 3.14159265358979"/>
    <axis xyz="0 1 0"/>
    <limit effort="120" velocity="1.5"/>
  </joint>

  <!-- fl top pad: 4 x 4 contact points over 0.15 m (x, along the flipper) x 0.05 m (y),
       centred 0.15 m from the axle on the top face of the track (z up at angle 0). -->
  <link name="fl_top_pad">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.05 0.005"/></geometry>
      <material name="pad_orange"/>
    </visual>
  </link>
  <joint name="fl_top_pad_joint" type="fixed">
    <parent link="fl"/>
    <child link="fl_top_pad"/>
    <origin xyz="0.15 0 0.075" rpy="0 0 0"/>
  </joint>

  <!-- fl bottom pad: 4 x 4 contact points over 0.15 m (x, along the flipper) x 0.05 m (y),
       centred 0.15 m from the axle on the bottom face of the track (rolled by pi: z down at angle 0). -->
  <link name="fl_bottom_pad">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.05 0.005"/></geometry>
      <material name="pad_orange"/>
    </visual>
  </link>
  <joint name="fl_bottom_pad_joint" type="fixed">
    <parent link="fl"/>
    <child link="fl_bottom_pad"/>
    <origin xyz="0.15 0 -0.075" rpy="3.14159265358979 0 0"/>
  </joint>

  <!-- fr top pad: 4 x 4 contact points over 0.15 m (x, along the flipper) x 0.05 m (y),
       centred 0.15 m from the axle on the top face of the track (z up at angle 0). -->
  <link name="fr_top_pad">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.05 0.005"/></geometry>
      <material name="pad_orange"/>
    </visual>
  </link>
  <joint name="fr_top_pad_joint" type="fixed">
    <parent link="fr"/>
    <child link="fr_top_pad"/>
    <origin xyz="0.15 0 0.075" rpy="0 0 0"/>
  </joint>

  <!-- fr bottom pad: 4 x 4 contact points over 0.15 m (x, along the flipper) x 0.05 m (y),
       centred 0.15 m from the axle on the bottom face of the track (rolled by pi: z down at angle 0). -->
  <link name="fr_bottom_pad">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.05 0.005"/></geometry>
      <material name="pad_orange"/>
    </visual>
  </link>
  <joint name="fr_bottom_pad_joint" type="fixed">
    <parent link="fr"/>
    <child link="fr_bottom_pad"/>
    <origin xyz="0.15 0 -0.075" rpy="3.14159265358979 0 0"/>
  </joint>

  <!-- bl top pad: 4 x 4 contact points over 0.15 m (x, along the flipper) x 0.05 m (y),
       centred 0.15 m from the axle on the top face of the track (z up at angle 0). -->
  <link name="bl_top_pad">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.05 0.005"/></geometry>
      <material name="pad_orange"/>
    </visual>
  </link>
  <joint name="bl_top_pad_joint" type="fixed">
    <parent link="bl"/>
    <child link="bl_top_pad"/>
    <origin xyz="0.15 0 0.075" rpy="0 0 0"/>
  </joint>

  <!-- bl bottom pad: 4 x 4 contact points over 0.15 m (x, along the flipper) x 0.05 m (y),
       centred 0.15 m from the axle on the bottom face of the track (rolled by pi: z down at angle 0). -->
  <link name="bl_bottom_pad">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.05 0.005"/></geometry>
      <material name="pad_orange"/>
    </visual>
  </link>
  <joint name="bl_bottom_pad_joint" type="fixed">
    <parent link="bl"/>
    <child link="bl_bottom_pad"/>
    <origin xyz="0.15 0 -0.075" rpy="3.14159265358979 0 0"/>
  </joint>

  <!-- br top pad: 4 x 4 contact points over 0.15 m (x, along the flipper) x 0.05 m (y),
       centred 0.15 m from the axle on the top face of the track (z up at angle 0). -->
  <link name="br_top_pad">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.05 0.005"/></geometry>
      <material name="pad_orange"/>
    </visual>
  </link>
  <joint name="br_top_pad_joint" type="fixed">
    <parent link="br"/>
    <child link="br_top_pad"/>
    <origin xyz="0.15 0 0.075" rpy="0 0 0"/>
  </joint>

  <!-- br bottom pad: 4 x 4 contact points over 0.15 m (x, along the flipper) x 0.05 m (y),
       centred 0.15 m from the axle on the bottom face of the track (rolled by pi: z down at angle 0). -->
  <link name="br_bottom_pad">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.15 0.05 0.005"/></geometry>
      <material name="pad_orange"/>
    </visual>
  </link>
  <joint name="br_bottom_pad_joint" type="fixed">
    <parent link="br"/>
    <child link="br_bottom_pad"/>
    <origin xyz="0.15 0 -0.075" rpy="3.14159265358979 0 0"/>
  </joint>
</robot>
