<?xml version="1.0"?>
<!-- parastiff limb macros: US, UPS and SPS limbs between a base point and a
     platform point, with their loop closure and elastic data.
     Lengths in m, moduli in Pa, angles in rad. At the home pose the platform frame
     sits at (px, py, pz) in the base frame with identity orientation; every joint
     coordinate is zero there, so the URDF's zero configuration is assembled. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">

  <!-- One limb. type: UPS (universal, prismatic, spherical), SPS (spherical as three
       revolute joints, prismatic, spherical) or US (universal, fixed rod, spherical).
       (ax, ay, az): base joint centre in the base frame; (bx, by, bz): platform joint
       centre in the platform frame. carrier: "true" puts the platform at the end of
       this limb (spherical joint in the tree) instead of closing it with a
       loop closure. components: the name of a macro (no parameters) that writes the
       leg's components in series, <segment>, <spring> and <joint> elements
       (docs/model-format.md), in place of the uniform rod of diameter, young and
       shear (which then only size the drawn tube and rod); it may read the
       property leg_name (this limb's name). joint_range [deg]: the URDF limits
       (+-joint_range) of a U joint's two revolutes; base_cone, platform_cone [deg]: the
       angular range of the joint at that end, written on the <limb> element (a cone
       about the leg's direction at home); each '' (the default) leaves it unlimited.
       cardan_offset [m]: the distance along the leg from the U joint's first axis to its
       second (an offset Cardan, a general 2R-P-S leg; 0, the default, an ideal U). -->
  <xacro:macro name="parastiff_limb"
               params="name type ax ay az bx by bz px py pz
                       min_length max_length diameter young shear
                       base_link:=base platform_link:=platform carrier:=false components:=''
                       joint_range:='' base_cone:='' platform_cone:='' cardan_offset:=0">
    <xacro:property name="dx" value="${px + bx - ax}"/>
    <xacro:property name="dy" value="${py + by - ay}"/>
    <xacro:property name="dz" value="${pz + bz - az}"/>
    <xacro:property name="home_length" value="${sqrt(dx*dx + dy*dy + dz*dz)}"/>
    <xacro:property name="yaw" value="${atan2(dy, dx)}"/>
    <xacro:property name="pitch" value="${atan2(sqrt(dx*dx + dy*dy), dz)}"/>
    <xacro:property name="tube_radius" value="${0.65 * diameter}"/>
    <xacro:property name="rod_radius" value="${0.5 * diameter}"/>
    <xacro:property name="part_length" value="${0.5 * home_length}"/>
    <xacro:property name="actuated" value="${type in ('UPS', 'SPS')}"/>
    <xacro:if value="${type not in ('UPS', 'SPS', 'US')}">
      ${xacro.fatal('limb ' + name + ': type must be UPS, SPS or US, got ' + type)}
    </xacro:if>
    <xacro:if value="${float(cardan_offset) != 0 and type == 'SPS'}">
      ${xacro.fatal('limb ' + name + ': cardan_offset needs a U joint at the base (UPS or US), got ' + type)}
    </xacro:if>
    <!-- B seen from the U joint's second axis (the tube's frame). -->
    <xacro:property name="tip_z" value="${home_length - float(cardan_offset)}"/>

    <!-- Base joint: its z axis points along the limb at home. -->
    <xacro:if value="${type == 'SPS'}">
      <xacro:parastiff_revolute name="${name}_s1" parent="${base_link}" child="${name}_s1_link"
                                xyz="${ax} ${ay} ${az}" rpy="0 ${pitch} ${yaw}" axis="1 0 0"/>
      <link name="${name}_s1_link"/>
      <xacro:parastiff_revolute name="${name}_s2" parent="${name}_s1_link" child="${name}_s2_link"
                                xyz="0 0 0" rpy="0 0 0" axis="0 1 0"/>
      <link name="${name}_s2_link"/>
      <xacro:parastiff_revolute name="${name}_s3" parent="${name}_s2_link" child="${name}_tube"
                                xyz="0 0 0" rpy="0 0 0" axis="0 0 1"/>
    </xacro:if>
    <xacro:unless value="${type == 'SPS'}">
      <xacro:parastiff_revolute name="${name}_u1" parent="${base_link}" child="${name}_u_cross"
                                xyz="${ax} ${ay} ${az}" rpy="0 ${pitch} ${yaw}" axis="1 0 0" limit_deg="${joint_range}"/>
      <link name="${name}_u_cross"/>
      <xacro:parastiff_revolute name="${name}_u2" parent="${name}_u_cross"
                                child="${name}_tube" xyz="0 0 ${cardan_offset}" rpy="0 0 0" axis="0 1 0" limit_deg="${joint_range}"/>
    </xacro:unless>

    <!-- Tube: the lower half of the limb, attached to the base joint. -->
    <link name="${name}_tube">
      <visual>
        <origin xyz="0 0 ${0.5 * part_length}" rpy="0 0 0"/>
        <geometry><cylinder radius="${tube_radius if actuated else rod_radius}" length="${part_length}"/></geometry>
        <material name="parastiff_tube"><color rgba="0.55 0.57 0.62 1"/></material>
      </visual>
      <!-- A steel tube round the rod (a solid bar for a US limb). -->
      <xacro:parastiff_tube_inertial outer="${tube_radius if actuated else rod_radius}" inner="${rod_radius if actuated else 0}"
                                     length="${part_length}" z="${0.5 * part_length}"/>
    </link>

    <xacro:if value="${actuated}">
      <!-- Actuated prismatic joint along the limb; zero is the home length. -->
      <joint name="${name}_p" type="prismatic">
        <parent link="${name}_tube"/>
        <child link="${name}_rod"/>
        <origin xyz="0 0 0" rpy="0 0 0"/>
        <axis xyz="0 0 1"/>
        <limit lower="${min_length - home_length}" upper="${max_length - home_length}"
               effort="1e5" velocity="1"/>
      </joint>
      <link name="${name}_rod">
        <visual>
          <origin xyz="0 0 ${1.5 * part_length}" rpy="0 0 0"/>
          <geometry><cylinder radius="${rod_radius}" length="${part_length}"/></geometry>
          <material name="parastiff_rod"><color rgba="0.80 0.80 0.82 1"/></material>
        </visual>
        <xacro:parastiff_tube_inertial outer="${rod_radius}" inner="0" length="${part_length}" z="${1.5 * part_length}"/>
      </link>
    </xacro:if>
    <xacro:unless value="${actuated}">
      <joint name="${name}_fixed_rod" type="fixed">
        <parent link="${name}_tube"/>
        <child link="${name}_rod"/>
        <origin xyz="0 0 0" rpy="0 0 0"/>
      </joint>
      <link name="${name}_rod">
        <visual>
          <origin xyz="0 0 ${1.5 * part_length}" rpy="0 0 0"/>
          <geometry><cylinder radius="${rod_radius}" length="${part_length}"/></geometry>
          <material name="parastiff_rod"><color rgba="0.80 0.80 0.82 1"/></material>
        </visual>
        <xacro:parastiff_tube_inertial outer="${rod_radius}" inner="0" length="${part_length}" z="${1.5 * part_length}"/>
      </link>
    </xacro:unless>

    <xacro:if value="${carrier}">
      <!-- Platform joint in the tree: three revolute joints about the base-frame
           axes at home, then the platform. -->
      <joint name="${name}_tip_pitch" type="fixed">
        <parent link="${name}_rod"/>
        <child link="${name}_tip_a"/>
        <origin xyz="0 0 ${tip_z}" rpy="0 ${-pitch} 0"/>
      </joint>
      <link name="${name}_tip_a"/>
      <joint name="${name}_tip_yaw" type="fixed">
        <parent link="${name}_tip_a"/>
        <child link="${name}_tip"/>
        <origin xyz="0 0 0" rpy="0 0 ${-yaw}"/>
      </joint>
      <link name="${name}_tip"/>
      <xacro:parastiff_revolute name="${name}_ps1" parent="${name}_tip" child="${name}_ps1_link"
                                xyz="0 0 0" rpy="0 0 0" axis="1 0 0"/>
      <link name="${name}_ps1_link"/>
      <xacro:parastiff_revolute name="${name}_ps2" parent="${name}_ps1_link" child="${name}_ps2_link"
                                xyz="0 0 0" rpy="0 0 0" axis="0 1 0"/>
      <link name="${name}_ps2_link"/>
      <xacro:parastiff_revolute name="${name}_ps3" parent="${name}_ps2_link" child="${name}_ps3_link"
                                xyz="0 0 0" rpy="0 0 0" axis="0 0 1"/>
      <link name="${name}_ps3_link"/>
      <joint name="${name}_to_platform" type="fixed">
        <parent link="${name}_ps3_link"/>
        <child link="${platform_link}"/>
        <origin xyz="${-bx} ${-by} ${-bz}" rpy="0 0 0"/>
      </joint>
      <limb name="${name}" carries_platform="true">
        <xacro:attribute name="base_cone" value="${'180 deg' if base_cone == '' else str(base_cone) + ' deg'}"/>
        <xacro:attribute name="platform_cone" value="${'180 deg' if platform_cone == '' else str(platform_cone) + ' deg'}"/>
        <xacro:parastiff_leg_data name="${name}" components="${components}" diameter="${diameter}" young="${young}" shear="${shear}"/>
      </limb>
    </xacro:if>
    <xacro:unless value="${carrier}">
      <loop_closure name="${name}_s" type="spherical">
        <link1 link="${name}_rod" xyz="0 0 ${tip_z}"/>
        <link2 link="${platform_link}" xyz="${bx} ${by} ${bz}"/>
      </loop_closure>
      <limb name="${name}" closure="${name}_s">
        <xacro:attribute name="base_cone" value="${'180 deg' if base_cone == '' else str(base_cone) + ' deg'}"/>
        <xacro:attribute name="platform_cone" value="${'180 deg' if platform_cone == '' else str(platform_cone) + ' deg'}"/>
        <xacro:parastiff_leg_data name="${name}" components="${components}" diameter="${diameter}" young="${young}" shear="${shear}"/>
      </limb>
    </xacro:unless>
  </xacro:macro>

  <!-- A limb's elastic data: the components macro named by ``components`` (called with
       the global property leg_name set to the limb's name), or the uniform rod. -->
  <xacro:macro name="parastiff_leg_data" params="name components diameter young shear">
    <xacro:if value="${components != ''}">
      <xacro:property name="leg_name" value="${name}" scope="global"/>
      <xacro:call macro="${components}"/>
    </xacro:if>
    <xacro:unless value="${components != ''}">
      <material young="${young}" shear="${shear}" yield_strength="${parastiff_yield_strength}"/>
      <section diameter="${diameter}"/>
    </xacro:unless>
  </xacro:macro>

  <!-- A revolute joint with limits wide enough for any pose of interest
       (URDF 'continuous' would load into Pinocchio with two coordinates). -->
  <xacro:macro name="parastiff_revolute" params="name parent child xyz rpy axis limit_deg:=''">
    <xacro:property name="half" value="${pi if limit_deg == '' else radians(float(limit_deg))}"/>
    <joint name="${name}" type="revolute">
      <parent link="${parent}"/>
      <child link="${child}"/>
      <origin xyz="${xyz}" rpy="${rpy}"/>
      <axis xyz="${axis}"/>
      <limit lower="${-half}" upper="${half}" effort="1e5" velocity="10"/>
    </joint>
  </xacro:macro>
</robot>
