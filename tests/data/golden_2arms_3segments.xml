<!-- Written by octomj 0.1.0. It uses the MuJoCo engine plugins octomj.buoyancy, octomj.hydrodynamics, octomj.radial from octomj's plugin library. Register them before loading it: in Python `import octomj`, or in any MuJoCo host mujoco.mj_loadPluginLibrary(PATH) with the PATH that `octomj plugins` prints (for MuJoCo's simulate program, copy that file into its plugin folder). -->
<mujoco model="octomj">
  <compiler angle="radian"/>

  <option timestep="0.0025" integrator="implicitfast" jacobian="sparse"/>

  <size nkey="1"/>

  <statistic extent="0.625" center="0 0 0.3"/>

  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>

  <default>
    <geom rgba="0.85 0.45 0.35 1"/>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="2" rgba="0.85 0.42 0.33 1" density="0"/>
    </default>
    <default class="collision">
      <geom contype="2" group="3" rgba="0.4 0.6 0.9 0.4" density="0"/>
    </default>
    <default class="muscle">

      <tendon width="0.0005" rgba="0.7 0.1 0.1 1"/>
      <general ctrlrange="0 1" ctrllimited="true"/>
    </default>
    <default class="ring">
      <site size="0.0008 0 0" group="4" rgba="0.9 0.9 0.2 1"/>
    </default>
  </default>

  <extension>
    <plugin plugin="octomj.hydrodynamics">
      <instance name="octomj_hydrodynamics">
        <config key="rho_water" value="1022.0"/>
        <config key="cd90" value="1.2"/>
        <config key="cf" value="0.024"/>
        <config key="current" value="0.0 0.0 0.0"/>
        <config key="body_linear_damping" value="0.05"/>
        <config key="body_angular_damping" value="0.001"/>
      </instance>
    </plugin>
    <plugin plugin="octomj.buoyancy">
      <instance name="octomj_buoyancy">
        <config key="rho_water" value="1022.0"/>
        <config key="bodies" value="body"/>
        <config key="volumes" value="0.00026808257310632905"/>
      </instance>
    </plugin>
    <plugin plugin="octomj.radial">
      <instance name="octomj_radial">
        <config key="stiffness" value="7853.981633974483 7853.981633974483 7853.981633974483 7853.981633974483 7853.981633974483 7853.981633974483"/>
        <config key="damping" value="30.410588038318128 20.70487262155632 11.108194608839081 30.410588038318128 20.70487262155632 11.108194608839081"/>
        <config key="rest" value="0.008666666666666666 0.005333333333333333 0.002 0.008666666666666666 0.005333333333333333 0.002"/>
      </instance>
    </plugin>
  </extension>

  <asset>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.25 0.45 0.65" rgb2="0.02 0.08 0.16" width="256" height="1536"/>
    <texture type="2d" colorspace="auto" name="sand" builtin="checker" rgb1="0.76 0.7 0.55" rgb2="0.68 0.62 0.48" width="300" height="300"/>
    <material name="sand" texture="sand" texrepeat="8 8"/>
    <mesh name="frustum01" vertex="0 0 -0.0833333 0.012 0 -0.0833333 0.00866667 0 0 0 0 0 0.0115911 0.00310583 -0.0833333 0.00837136 0.0022431 0 0.0103923 0.006 -0.0833333 0.00750555 0.00433333 0 0.00848528 0.00848528 -0.0833333 0.00612826 0.00612826 0 0.006 0.0103923 -0.0833333 0.00433333 0.00750555 0 0.00310583 0.0115911 -0.0833333 0.0022431 0.00837136 0 0 0.012 -0.0833333 0 0.00866667 0 -0.00310583 0.0115911 -0.0833333 -0.0022431 0.00837136 0 -0.006 0.0103923 -0.0833333 -0.00433333 0.00750555 0 -0.00848528 0.00848528 -0.0833333 -0.00612826 0.00612826 0 -0.0103923 0.006 -0.0833333 -0.00750555 0.00433333 0 -0.0115911 0.00310583 -0.0833333 -0.00837136 0.0022431 0 -0.012 0 -0.0833333 -0.00866667 0 0 -0.0115911 -0.00310583 -0.0833333 -0.00837136 -0.0022431 0 -0.0103923 -0.006 -0.0833333 -0.00750555 -0.00433333 0 -0.00848528 -0.00848528 -0.0833333 -0.00612826 -0.00612826 0 -0.006 -0.0103923 -0.0833333 -0.00433333 -0.00750555 0 -0.00310583 -0.0115911 -0.0833333 -0.0022431 -0.00837136 0 0 -0.012 -0.0833333 0 -0.00866667 0 0.00310583 -0.0115911 -0.0833333 0.0022431 -0.00837136 0 0.006 -0.0103923 -0.0833333 0.00433333 -0.00750555 0 0.00848528 -0.00848528 -0.0833333 0.00612826 -0.00612826 0 0.0103923 -0.006 -0.0833333 0.00750555 -0.00433333 0 0.0115911 -0.00310583 -0.0833333 0.00837136 -0.0022431 0" face="1 0 4 1 4 2 2 4 5 2 5 3 4 0 6 4 6 5 5 6 7 5 7 3 6 0 8 6 8 7 7 8 9 7 9 3 8 0 10 8 10 9 9 10 11 9 11 3 10 0 12 10 12 11 11 12 13 11 13 3 12 0 14 12 14 13 13 14 15 13 15 3 14 0 16 14 16 15 15 16 17 15 17 3 16 0 18 16 18 17 17 18 19 17 19 3 18 0 20 18 20 19 19 20 21 19 21 3 20 0 22 20 22 21 21 22 23 21 23 3 22 0 24 22 24 23 23 24 25 23 25 3 24 0 26 24 26 25 25 26 27 25 27 3 26 0 28 26 28 27 27 28 29 27 29 3 28 0 30 28 30 29 29 30 31 29 31 3 30 0 32 30 32 31 31 32 33 31 33 3 32 0 34 32 34 33 33 34 35 33 35 3 34 0 36 34 36 35 35 36 37 35 37 3 36 0 38 36 38 37 37 38 39 37 39 3 38 0 40 38 40 39 39 40 41 39 41 3 40 0 42 40 42 41 41 42 43 41 43 3 42 0 44 42 44 43 43 44 45 43 45 3 44 0 46 44 46 45 45 46 47 45 47 3 46 0 48 46 48 47 47 48 49 47 49 3 48 0 1 48 1 49 49 1 2 49 2 3"/>
    <mesh name="frustum02" vertex="0 0 -0.0833333 0.00866667 0 -0.0833333 0.00533333 0 0 0 0 0 0.00837136 0.0022431 -0.0833333 0.0051516 0.00138037 0 0.00750555 0.00433333 -0.0833333 0.0046188 0.00266667 0 0.00612826 0.00612826 -0.0833333 0.00377124 0.00377124 0 0.00433333 0.00750555 -0.0833333 0.00266667 0.0046188 0 0.0022431 0.00837136 -0.0833333 0.00138037 0.0051516 0 0 0.00866667 -0.0833333 0 0.00533333 0 -0.0022431 0.00837136 -0.0833333 -0.00138037 0.0051516 0 -0.00433333 0.00750555 -0.0833333 -0.00266667 0.0046188 0 -0.00612826 0.00612826 -0.0833333 -0.00377124 0.00377124 0 -0.00750555 0.00433333 -0.0833333 -0.0046188 0.00266667 0 -0.00837136 0.0022431 -0.0833333 -0.0051516 0.00138037 0 -0.00866667 0 -0.0833333 -0.00533333 0 0 -0.00837136 -0.0022431 -0.0833333 -0.0051516 -0.00138037 0 -0.00750555 -0.00433333 -0.0833333 -0.0046188 -0.00266667 0 -0.00612826 -0.00612826 -0.0833333 -0.00377124 -0.00377124 0 -0.00433333 -0.00750555 -0.0833333 -0.00266667 -0.0046188 0 -0.0022431 -0.00837136 -0.0833333 -0.00138037 -0.0051516 0 0 -0.00866667 -0.0833333 0 -0.00533333 0 0.0022431 -0.00837136 -0.0833333 0.00138037 -0.0051516 0 0.00433333 -0.00750555 -0.0833333 0.00266667 -0.0046188 0 0.00612826 -0.00612826 -0.0833333 0.00377124 -0.00377124 0 0.00750555 -0.00433333 -0.0833333 0.0046188 -0.00266667 0 0.00837136 -0.0022431 -0.0833333 0.0051516 -0.00138037 0" face="1 0 4 1 4 2 2 4 5 2 5 3 4 0 6 4 6 5 5 6 7 5 7 3 6 0 8 6 8 7 7 8 9 7 9 3 8 0 10 8 10 9 9 10 11 9 11 3 10 0 12 10 12 11 11 12 13 11 13 3 12 0 14 12 14 13 13 14 15 13 15 3 14 0 16 14 16 15 15 16 17 15 17 3 16 0 18 16 18 17 17 18 19 17 19 3 18 0 20 18 20 19 19 20 21 19 21 3 20 0 22 20 22 21 21 22 23 21 23 3 22 0 24 22 24 23 23 24 25 23 25 3 24 0 26 24 26 25 25 26 27 25 27 3 26 0 28 26 28 27 27 28 29 27 29 3 28 0 30 28 30 29 29 30 31 29 31 3 30 0 32 30 32 31 31 32 33 31 33 3 32 0 34 32 34 33 33 34 35 33 35 3 34 0 36 34 36 35 35 36 37 35 37 3 36 0 38 36 38 37 37 38 39 37 39 3 38 0 40 38 40 39 39 40 41 39 41 3 40 0 42 40 42 41 41 42 43 41 43 3 42 0 44 42 44 43 43 44 45 43 45 3 44 0 46 44 46 45 45 46 47 45 47 3 46 0 48 46 48 47 47 48 49 47 49 3 48 0 1 48 1 49 49 1 2 49 2 3"/>
    <mesh name="frustum03" vertex="0 0 -0.0833333 0.00533333 0 -0.0833333 0.002 0 0 0 0 0 0.0051516 0.00138037 -0.0833333 0.00193185 0.000517638 0 0.0046188 0.00266667 -0.0833333 0.00173205 0.001 0 0.00377124 0.00377124 -0.0833333 0.00141421 0.00141421 0 0.00266667 0.0046188 -0.0833333 0.001 0.00173205 0 0.00138037 0.0051516 -0.0833333 0.000517638 0.00193185 0 0 0.00533333 -0.0833333 0 0.002 0 -0.00138037 0.0051516 -0.0833333 -0.000517638 0.00193185 0 -0.00266667 0.0046188 -0.0833333 -0.001 0.00173205 0 -0.00377124 0.00377124 -0.0833333 -0.00141421 0.00141421 0 -0.0046188 0.00266667 -0.0833333 -0.00173205 0.001 0 -0.0051516 0.00138037 -0.0833333 -0.00193185 0.000517638 0 -0.00533333 0 -0.0833333 -0.002 0 0 -0.0051516 -0.00138037 -0.0833333 -0.00193185 -0.000517638 0 -0.0046188 -0.00266667 -0.0833333 -0.00173205 -0.001 0 -0.00377124 -0.00377124 -0.0833333 -0.00141421 -0.00141421 0 -0.00266667 -0.0046188 -0.0833333 -0.001 -0.00173205 0 -0.00138037 -0.0051516 -0.0833333 -0.000517638 -0.00193185 0 0 -0.00533333 -0.0833333 0 -0.002 0 0.00138037 -0.0051516 -0.0833333 0.000517638 -0.00193185 0 0.00266667 -0.0046188 -0.0833333 0.001 -0.00173205 0 0.00377124 -0.00377124 -0.0833333 0.00141421 -0.00141421 0 0.0046188 -0.00266667 -0.0833333 0.00173205 -0.001 0 0.0051516 -0.00138037 -0.0833333 0.00193185 -0.000517638 0" face="1 0 4 1 4 2 2 4 5 2 5 3 4 0 6 4 6 5 5 6 7 5 7 3 6 0 8 6 8 7 7 8 9 7 9 3 8 0 10 8 10 9 9 10 11 9 11 3 10 0 12 10 12 11 11 12 13 11 13 3 12 0 14 12 14 13 13 14 15 13 15 3 14 0 16 14 16 15 15 16 17 15 17 3 16 0 18 16 18 17 17 18 19 17 19 3 18 0 20 18 20 19 19 20 21 19 21 3 20 0 22 20 22 21 21 22 23 21 23 3 22 0 24 22 24 23 23 24 25 23 25 3 24 0 26 24 26 25 25 26 27 25 27 3 26 0 28 26 28 27 27 28 29 27 29 3 28 0 30 28 30 29 29 30 31 29 31 3 30 0 32 30 32 31 31 32 33 31 33 3 32 0 34 32 34 33 33 34 35 33 35 3 34 0 36 34 36 35 35 36 37 35 37 3 36 0 38 36 38 37 37 38 39 37 39 3 38 0 40 38 40 39 39 40 41 39 41 3 40 0 42 40 42 41 41 42 43 41 43 3 42 0 44 42 44 43 43 44 45 43 45 3 44 0 46 44 46 45 45 46 47 45 47 3 46 0 48 46 48 47 47 48 49 47 49 3 48 0 1 48 1 49 49 1 2 49 2 3"/>
  </asset>

  <worldbody>
    <geom name="floor" size="5 5 0.05" type="plane" conaffinity="3" rgba="0.5 0.5 0.5 1" material="sand"/>
    <camera name="overview" quat="0.894427 0.447214 0 0" pos="0 -1 1.05"/>
    <camera name="top" pos="0 0 1.55"/>
    <light name="sun" castshadow="false" pos="0 0 3" diffuse="0.8 0.8 0.8"/>
    <light name="fill" castshadow="false" pos="1 -1 2" dir="-0.408248 0.408248 -0.816497" diffuse="0.3 0.3 0.35"/>
    <body name="body" pos="0 0 0.3">
      <inertial pos="0 0 0" mass="0.279878" diaginertia="0.000179122 0.000179122 0.000179122"/>
      <joint name="body_free" type="free"/>
      <geom name="body_visual" class="visual" size="0.04 0.04 0.046" type="ellipsoid" rgba="0.8 0.4 0.32 1"/>
      <geom name="body_collision" class="collision" size="0.04"/>
      <site name="mouth" size="0.004" pos="0 0 -0.04" group="4" rgba="0.2 0.1 0.1 1"/>
      <body name="arm1_base" pos="0.0347265 0.0143842 -0.0136808" quat="0.318662 0.455096 0.6811 0.476911">
        <inertial pos="0 0 0" mass="0.0147187" diaginertia="1.05975e-06 1.05975e-06 1.05975e-06"/>
        <body name="arm1_seg01" pos="0 0 0.0833333">
          <inertial pos="0 0 0" mass="0.0215416" diaginertia="1.28707e-05 1.28707e-05 8.09005e-07"/>
          <joint name="arm1_seg01_strut" type="slide" stiffness="121.81" range="0.025 0.208333" ref="0.0833333" springref="0.0833333" armature="0.00743895" damping="2.51843" limited="true"/>
          <joint name="arm1_seg01_bend_u" stiffness="0.00228732" range="-1.2 1.2" armature="2.21108e-07" damping="4.57464e-05" axis="1 0 0" limited="true"/>
          <joint name="arm1_seg01_bend_v" stiffness="0.00228732" range="-1.2 1.2" armature="2.21108e-07" damping="4.57464e-05" axis="0 1 0" limited="true"/>
          <geom name="arm1_seg01_visual" class="visual" type="mesh" mesh="frustum01"/>
          <geom name="arm1_seg01_collision" class="collision" size="0.0103333 0.0416667" pos="0 0 -0.0416667" quat="0 1 0 0" type="capsule"/>
          <site name="arm1_seg01_sucker" size="0.00361667" pos="0 -0.0129167 -0.0416667" group="4" rgba="0.95 0.85 0.8 1"/>
          <body name="arm1_seg02" pos="0 0 0.0833333">
            <inertial pos="0 0 0" mass="0.00878669" diaginertia="5.14737e-06 5.14737e-06 1.24966e-07"/>
            <joint name="arm1_seg02_strut" type="slide" stiffness="56.4649" range="0.025 0.208333" ref="0.0833333" springref="0.0833333" armature="0.00342539" damping="1.1505" limited="true"/>
            <joint name="arm1_seg02_bend_u" stiffness="0.000401528" range="-1.2 1.2" armature="3.88144e-08" damping="8.03056e-06" axis="1 0 0" limited="true"/>
            <joint name="arm1_seg02_bend_v" stiffness="0.000401528" range="-1.2 1.2" armature="3.88144e-08" damping="8.03056e-06" axis="0 1 0" limited="true"/>
            <geom name="arm1_seg02_visual" class="visual" type="mesh" mesh="frustum02"/>
            <geom name="arm1_seg02_collision" class="collision" size="0.007 0.0416667" pos="0 0 -0.0416667" quat="0 1 0 0" type="capsule"/>
            <site name="arm1_seg02_sucker" size="0.00245" pos="0 -0.00875 -0.0416667" group="4" rgba="0.95 0.85 0.8 1"/>
            <body name="arm1_seg03" pos="0 0 0.0833333">
              <inertial pos="0 0 0" mass="0.00196384" diaginertia="2.86085e-07 2.86085e-07 3.92769e-09"/>
              <joint name="arm1_seg03_strut" type="slide" stiffness="16.2525" range="0.025 0.208333" ref="0.0833333" springref="0.0833333" armature="0.000982488" damping="0.32665" limited="true"/>
              <joint name="arm1_seg03_bend_u" stiffness="1.62525e-05" range="-1.2 1.2" armature="1.57108e-09" damping="3.2505e-07" axis="1 0 0" limited="true"/>
              <joint name="arm1_seg03_bend_v" stiffness="1.62525e-05" range="-1.2 1.2" armature="1.57108e-09" damping="3.2505e-07" axis="0 1 0" limited="true"/>
              <geom name="arm1_seg03_visual" class="visual" type="mesh" mesh="frustum03"/>
              <geom name="arm1_seg03_collision" class="collision" size="0.00366667 0.0416667" pos="0 0 -0.0416667" quat="0 1 0 0" type="capsule"/>
              <site name="arm1_seg03_sucker" size="0.00128333" pos="0 -0.00458333 -0.0416667" group="4" rgba="0.95 0.85 0.8 1"/>
            </body>
          </body>
        </body>
      </body>
      <body name="arm2_base" pos="0.0143842 0.0347265 -0.0136808" quat="0.111899 0.159809 0.803412 0.562555">
        <inertial pos="0 0 0" mass="0.0147187" diaginertia="1.05975e-06 1.05975e-06 1.05975e-06"/>
        <body name="arm2_seg01" pos="0 0 0.0833333">
          <inertial pos="0 0 0" mass="0.0215416" diaginertia="1.28707e-05 1.28707e-05 8.09005e-07"/>
          <joint name="arm2_seg01_strut" type="slide" stiffness="121.81" range="0.025 0.208333" ref="0.0833333" springref="0.0833333" armature="0.00743895" damping="2.51843" limited="true"/>
          <joint name="arm2_seg01_bend_u" stiffness="0.00228732" range="-1.2 1.2" armature="2.21108e-07" damping="4.57464e-05" axis="1 0 0" limited="true"/>
          <joint name="arm2_seg01_bend_v" stiffness="0.00228732" range="-1.2 1.2" armature="2.21108e-07" damping="4.57464e-05" axis="0 1 0" limited="true"/>
          <geom name="arm2_seg01_visual" class="visual" type="mesh" mesh="frustum01"/>
          <geom name="arm2_seg01_collision" class="collision" size="0.0103333 0.0416667" pos="0 0 -0.0416667" quat="0 1 0 0" type="capsule"/>
          <site name="arm2_seg01_sucker" size="0.00361667" pos="0 -0.0129167 -0.0416667" group="4" rgba="0.95 0.85 0.8 1"/>
          <body name="arm2_seg02" pos="0 0 0.0833333">
            <inertial pos="0 0 0" mass="0.00878669" diaginertia="5.14737e-06 5.14737e-06 1.24966e-07"/>
            <joint name="arm2_seg02_strut" type="slide" stiffness="56.4649" range="0.025 0.208333" ref="0.0833333" springref="0.0833333" armature="0.00342539" damping="1.1505" limited="true"/>
            <joint name="arm2_seg02_bend_u" stiffness="0.000401528" range="-1.2 1.2" armature="3.88144e-08" damping="8.03056e-06" axis="1 0 0" limited="true"/>
            <joint name="arm2_seg02_bend_v" stiffness="0.000401528" range="-1.2 1.2" armature="3.88144e-08" damping="8.03056e-06" axis="0 1 0" limited="true"/>
            <geom name="arm2_seg02_visual" class="visual" type="mesh" mesh="frustum02"/>
            <geom name="arm2_seg02_collision" class="collision" size="0.007 0.0416667" pos="0 0 -0.0416667" quat="0 1 0 0" type="capsule"/>
            <site name="arm2_seg02_sucker" size="0.00245" pos="0 -0.00875 -0.0416667" group="4" rgba="0.95 0.85 0.8 1"/>
            <body name="arm2_seg03" pos="0 0 0.0833333">
              <inertial pos="0 0 0" mass="0.00196384" diaginertia="2.86085e-07 2.86085e-07 3.92769e-09"/>
              <joint name="arm2_seg03_strut" type="slide" stiffness="16.2525" range="0.025 0.208333" ref="0.0833333" springref="0.0833333" armature="0.000982488" damping="0.32665" limited="true"/>
              <joint name="arm2_seg03_bend_u" stiffness="1.62525e-05" range="-1.2 1.2" armature="1.57108e-09" damping="3.2505e-07" axis="1 0 0" limited="true"/>
              <joint name="arm2_seg03_bend_v" stiffness="1.62525e-05" range="-1.2 1.2" armature="1.57108e-09" damping="3.2505e-07" axis="0 1 0" limited="true"/>
              <geom name="arm2_seg03_visual" class="visual" type="mesh" mesh="frustum03"/>
              <geom name="arm2_seg03_collision" class="collision" size="0.00366667 0.0416667" pos="0 0 -0.0416667" quat="0 1 0 0" type="capsule"/>
              <site name="arm2_seg03_sucker" size="0.00128333" pos="0 -0.00458333 -0.0416667" group="4" rgba="0.95 0.85 0.8 1"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <fixed name="arm1_seg01_long1" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg01_strut" coef="1"/>
      <joint joint="arm1_seg01_bend_v" coef="-0.00866667"/>
      <joint joint="arm1_seg01_bend_u" coef="0"/>
    </fixed>
    <fixed name="arm1_seg01_long2" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg01_strut" coef="1"/>
      <joint joint="arm1_seg01_bend_v" coef="-5.3068e-19"/>
      <joint joint="arm1_seg01_bend_u" coef="0.00866667"/>
    </fixed>
    <fixed name="arm1_seg01_long3" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg01_strut" coef="1"/>
      <joint joint="arm1_seg01_bend_v" coef="0.00866667"/>
      <joint joint="arm1_seg01_bend_u" coef="1.06136e-18"/>
    </fixed>
    <fixed name="arm1_seg01_long4" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg01_strut" coef="1"/>
      <joint joint="arm1_seg01_bend_v" coef="1.59204e-18"/>
      <joint joint="arm1_seg01_bend_u" coef="-0.00866667"/>
    </fixed>
    <fixed name="arm1_seg02_long1" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg02_strut" coef="1"/>
      <joint joint="arm1_seg02_bend_v" coef="-0.00533333"/>
      <joint joint="arm1_seg02_bend_u" coef="0"/>
    </fixed>
    <fixed name="arm1_seg02_long2" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg02_strut" coef="1"/>
      <joint joint="arm1_seg02_bend_v" coef="-3.26572e-19"/>
      <joint joint="arm1_seg02_bend_u" coef="0.00533333"/>
    </fixed>
    <fixed name="arm1_seg02_long3" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg02_strut" coef="1"/>
      <joint joint="arm1_seg02_bend_v" coef="0.00533333"/>
      <joint joint="arm1_seg02_bend_u" coef="6.53145e-19"/>
    </fixed>
    <fixed name="arm1_seg02_long4" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg02_strut" coef="1"/>
      <joint joint="arm1_seg02_bend_v" coef="9.79717e-19"/>
      <joint joint="arm1_seg02_bend_u" coef="-0.00533333"/>
    </fixed>
    <fixed name="arm1_seg03_long1" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg03_strut" coef="1"/>
      <joint joint="arm1_seg03_bend_v" coef="-0.002"/>
      <joint joint="arm1_seg03_bend_u" coef="0"/>
    </fixed>
    <fixed name="arm1_seg03_long2" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg03_strut" coef="1"/>
      <joint joint="arm1_seg03_bend_v" coef="-1.22465e-19"/>
      <joint joint="arm1_seg03_bend_u" coef="0.002"/>
    </fixed>
    <fixed name="arm1_seg03_long3" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg03_strut" coef="1"/>
      <joint joint="arm1_seg03_bend_v" coef="0.002"/>
      <joint joint="arm1_seg03_bend_u" coef="2.44929e-19"/>
    </fixed>
    <fixed name="arm1_seg03_long4" class="muscle" springlength="0.0833333">
      <joint joint="arm1_seg03_strut" coef="1"/>
      <joint joint="arm1_seg03_bend_v" coef="3.67394e-19"/>
      <joint joint="arm1_seg03_bend_u" coef="-0.002"/>
    </fixed>
    <fixed name="arm2_seg01_long1" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg01_strut" coef="1"/>
      <joint joint="arm2_seg01_bend_v" coef="-0.00866667"/>
      <joint joint="arm2_seg01_bend_u" coef="0"/>
    </fixed>
    <fixed name="arm2_seg01_long2" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg01_strut" coef="1"/>
      <joint joint="arm2_seg01_bend_v" coef="-5.3068e-19"/>
      <joint joint="arm2_seg01_bend_u" coef="0.00866667"/>
    </fixed>
    <fixed name="arm2_seg01_long3" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg01_strut" coef="1"/>
      <joint joint="arm2_seg01_bend_v" coef="0.00866667"/>
      <joint joint="arm2_seg01_bend_u" coef="1.06136e-18"/>
    </fixed>
    <fixed name="arm2_seg01_long4" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg01_strut" coef="1"/>
      <joint joint="arm2_seg01_bend_v" coef="1.59204e-18"/>
      <joint joint="arm2_seg01_bend_u" coef="-0.00866667"/>
    </fixed>
    <fixed name="arm2_seg02_long1" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg02_strut" coef="1"/>
      <joint joint="arm2_seg02_bend_v" coef="-0.00533333"/>
      <joint joint="arm2_seg02_bend_u" coef="0"/>
    </fixed>
    <fixed name="arm2_seg02_long2" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg02_strut" coef="1"/>
      <joint joint="arm2_seg02_bend_v" coef="-3.26572e-19"/>
      <joint joint="arm2_seg02_bend_u" coef="0.00533333"/>
    </fixed>
    <fixed name="arm2_seg02_long3" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg02_strut" coef="1"/>
      <joint joint="arm2_seg02_bend_v" coef="0.00533333"/>
      <joint joint="arm2_seg02_bend_u" coef="6.53145e-19"/>
    </fixed>
    <fixed name="arm2_seg02_long4" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg02_strut" coef="1"/>
      <joint joint="arm2_seg02_bend_v" coef="9.79717e-19"/>
      <joint joint="arm2_seg02_bend_u" coef="-0.00533333"/>
    </fixed>
    <fixed name="arm2_seg03_long1" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg03_strut" coef="1"/>
      <joint joint="arm2_seg03_bend_v" coef="-0.002"/>
      <joint joint="arm2_seg03_bend_u" coef="0"/>
    </fixed>
    <fixed name="arm2_seg03_long2" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg03_strut" coef="1"/>
      <joint joint="arm2_seg03_bend_v" coef="-1.22465e-19"/>
      <joint joint="arm2_seg03_bend_u" coef="0.002"/>
    </fixed>
    <fixed name="arm2_seg03_long3" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg03_strut" coef="1"/>
      <joint joint="arm2_seg03_bend_v" coef="0.002"/>
      <joint joint="arm2_seg03_bend_u" coef="2.44929e-19"/>
    </fixed>
    <fixed name="arm2_seg03_long4" class="muscle" springlength="0.0833333">
      <joint joint="arm2_seg03_strut" coef="1"/>
      <joint joint="arm2_seg03_bend_v" coef="3.67394e-19"/>
      <joint joint="arm2_seg03_bend_u" coef="-0.002"/>
    </fixed>
  </tendon>

  <equality>
    <weld name="arm1_seg01_sucker" body1="arm1_seg01" body2="world" relpose="0 0 0 1 0 0 0" active="false" solref="0.005"/>
    <weld name="arm1_seg02_sucker" body1="arm1_seg02" body2="world" relpose="0 0 0 1 0 0 0" active="false" solref="0.005"/>
    <weld name="arm1_seg03_sucker" body1="arm1_seg03" body2="world" relpose="0 0 0 1 0 0 0" active="false" solref="0.005"/>
    <weld name="arm2_seg01_sucker" body1="arm2_seg01" body2="world" relpose="0 0 0 1 0 0 0" active="false" solref="0.005"/>
    <weld name="arm2_seg02_sucker" body1="arm2_seg02" body2="world" relpose="0 0 0 1 0 0 0" active="false" solref="0.005"/>
    <weld name="arm2_seg03_sucker" body1="arm2_seg03" body2="world" relpose="0 0 0 1 0 0 0" active="false" solref="0.005"/>
  </equality>

  <actuator>
    <general name="arm1_seg01_long1" class="muscle" tendon="arm1_seg01_long1" gainprm="-2.11476"/>
    <general name="arm1_seg01_long2" class="muscle" tendon="arm1_seg01_long2" gainprm="-2.11476"/>
    <general name="arm1_seg01_long3" class="muscle" tendon="arm1_seg01_long3" gainprm="-2.11476"/>
    <general name="arm1_seg01_long4" class="muscle" tendon="arm1_seg01_long4" gainprm="-2.11476"/>
    <general name="arm1_seg01_radial" class="muscle" joint="arm1_seg01_strut" gear="-0.052" gainprm="-79.4444"/>
    <general name="arm1_seg02_long1" class="muscle" tendon="arm1_seg02_long1" gainprm="-0.980293"/>
    <general name="arm1_seg02_long2" class="muscle" tendon="arm1_seg02_long2" gainprm="-0.980293"/>
    <general name="arm1_seg02_long3" class="muscle" tendon="arm1_seg02_long3" gainprm="-0.980293"/>
    <general name="arm1_seg02_long4" class="muscle" tendon="arm1_seg02_long4" gainprm="-0.980293"/>
    <general name="arm1_seg02_radial" class="muscle" joint="arm1_seg02_strut" gear="-0.032" gainprm="-48.8889"/>
    <general name="arm1_seg03_long1" class="muscle" tendon="arm1_seg03_long1" gainprm="-0.282162"/>
    <general name="arm1_seg03_long2" class="muscle" tendon="arm1_seg03_long2" gainprm="-0.282162"/>
    <general name="arm1_seg03_long3" class="muscle" tendon="arm1_seg03_long3" gainprm="-0.282162"/>
    <general name="arm1_seg03_long4" class="muscle" tendon="arm1_seg03_long4" gainprm="-0.282162"/>
    <general name="arm1_seg03_radial" class="muscle" joint="arm1_seg03_strut" gear="-0.012" gainprm="-18.3333"/>
    <general name="arm2_seg01_long1" class="muscle" tendon="arm2_seg01_long1" gainprm="-2.11476"/>
    <general name="arm2_seg01_long2" class="muscle" tendon="arm2_seg01_long2" gainprm="-2.11476"/>
    <general name="arm2_seg01_long3" class="muscle" tendon="arm2_seg01_long3" gainprm="-2.11476"/>
    <general name="arm2_seg01_long4" class="muscle" tendon="arm2_seg01_long4" gainprm="-2.11476"/>
    <general name="arm2_seg01_radial" class="muscle" joint="arm2_seg01_strut" gear="-0.052" gainprm="-79.4444"/>
    <general name="arm2_seg02_long1" class="muscle" tendon="arm2_seg02_long1" gainprm="-0.980293"/>
    <general name="arm2_seg02_long2" class="muscle" tendon="arm2_seg02_long2" gainprm="-0.980293"/>
    <general name="arm2_seg02_long3" class="muscle" tendon="arm2_seg02_long3" gainprm="-0.980293"/>
    <general name="arm2_seg02_long4" class="muscle" tendon="arm2_seg02_long4" gainprm="-0.980293"/>
    <general name="arm2_seg02_radial" class="muscle" joint="arm2_seg02_strut" gear="-0.032" gainprm="-48.8889"/>
    <general name="arm2_seg03_long1" class="muscle" tendon="arm2_seg03_long1" gainprm="-0.282162"/>
    <general name="arm2_seg03_long2" class="muscle" tendon="arm2_seg03_long2" gainprm="-0.282162"/>
    <general name="arm2_seg03_long3" class="muscle" tendon="arm2_seg03_long3" gainprm="-0.282162"/>
    <general name="arm2_seg03_long4" class="muscle" tendon="arm2_seg03_long4" gainprm="-0.282162"/>
    <general name="arm2_seg03_radial" class="muscle" joint="arm2_seg03_strut" gear="-0.012" gainprm="-18.3333"/>
  </actuator>

  <custom>
    <numeric name="arm1_base_radius" size="1" data="0.012"/>
    <numeric name="arm1_nominal_radii" size="4" data="0.012 0.00866667 0.00533333 0.002"/>
    <numeric name="arm1_nominal_struts" size="3" data="0.0833333 0.0833333 0.0833333"/>
    <numeric name="arm2_base_radius" size="1" data="0.012"/>
    <numeric name="arm2_nominal_radii" size="4" data="0.012 0.00866667 0.00533333 0.002"/>
    <numeric name="arm2_nominal_struts" size="3" data="0.0833333 0.0833333 0.0833333"/>
  </custom>

  <keyframe>
    <key name="home"/>
  </keyframe>
</mujoco>
