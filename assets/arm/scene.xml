<!-- Written by octomj 0.1.0: the scene of arm.xml, which needs octomj's engine plugins (see README.md). -->
<mujoco model="arm scene">
  <include file="arm.xml" />
  <asset>
    <texture type="skybox" colorspace="auto" name="sky" builtin="gradient" rgb1="0.25 0.45 0.65" rgb2="0.02 0.08 0.16" width="256" height="1536" />
    <texture type="2d" colorspace="auto" name="sand" builtin="checker" rgb1="0.76 0.7 0.55" rgb2="0.68 0.62 0.48" width="300" height="300" />
    <material name="sand" texture="sand" texrepeat="8 8" />
  </asset>
  <worldbody>
    <geom name="floor" size="5 5 0.05" type="plane" conaffinity="3" material="sand" />
    <camera name="side" quat="0.707107 0.707107 0 0" pos="0.125 -0.55 0.3" />
    <camera name="overview" quat="0.866029 0.499994 0 0" pos="0.125 -0.5 0.6" />
    <light name="sun" castshadow="false" pos="0 0 3" diffuse="0.8 0.8 0.8" />
    <light name="fill" castshadow="false" pos="1 -1 2" dir="-0.408248 0.408248 -0.816497" diffuse="0.3 0.3 0.35" />
  </worldbody>
</mujoco>
