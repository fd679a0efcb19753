<mujoco model="fuzz finger">
  <!-- A small model using every MJCF feature the loader reads: the fuzzer's seed. -->
  <compiler angle="degree" eulerseq="xyz" meshdir="."/>
  <include file="finger_defaults.xml"/>
  <asset>
    <mesh name="tip" file="box.obj" scale="0.01 0.01 0.02"/>
  </asset>
  <worldbody>
    <body name="palm" pos="0 0 0.1" quat="1 0 0 0">
      <geom type="box" size="0.03 0.01 0.04" class="solid"/>
      <site name="palm_pad" pos="0 0.01 0" zaxis="0 1 0"/>
      <site name="origin" pos="0 -0.01 0.03"/>
      <body name="proximal" pos="0 0 0.04" childclass="finger">
        <joint name="mcp" range="-20 90"/>
        <joint name="abd" axis="0 1 0" range="-15 15"/>
        <geom name="proximal_geom" type="capsule" fromto="0 0 0 0 0 0.04" size="0.009"/>
        <geom name="knuckle" type="cylinder" size="0.008 0.01" euler="0 90 0"/>
        <site name="via" pos="0 -0.01 0.02"/>
        <body name="distal" pos="0 0 0.04" axisangle="1 0 0 5">
          <joint name="pip" range="0 100" ref="2"/>
          <geom type="mesh" mesh="tip" pos="0 0 0.01"/>
          <geom type="ellipsoid" size="0.008 0.006 0.01" xyaxes="1 0 0 0 1 0" contype="0" conaffinity="0"/>
          <site name="distal_pad" pos="0 0.009 0.01" euler="-90 0 0"/>
          <site name="insertion" pos="0 -0.008 0.02"/>
        </body>
      </body>
      <body name="slider" pos="0.04 0 0">
        <joint name="slide" type="slide" axis="0 0 1" range="-0.01 0.01"/>
        <geom type="sphere" size="0.01"/>
      </body>
      <body name="ball" pos="-0.04 0 0"><joint type="ball"/><geom size="0.005"/></body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="coupling"><joint joint="mcp" coef="1"/><joint joint="pip" coef="0.5"/></fixed>
    <spatial name="flexor">
      <site site="origin"/><geom geom="knuckle" sidesite="via"/><site site="via"/>
      <pulley divisor="2"/><site site="via"/><site site="insertion"/>
    </spatial>
  </tendon>
  <actuator>
    <motor name="m_mcp" joint="mcp" gear="2" forcerange="-1 1"/>
    <motor name="m_slide" joint="slide" forcelimited="true" forcerange="-5 5"/>
    <general name="g_coupling" tendon="coupling" forcerange="-3 0"/>
    <muscle name="flexor_muscle" tendon="flexor" force="40"/>
  </actuator>
  <custom><text name="joint_inequalities" data="pip &lt;= mcp"/><text name="source" data="fuzz seed"/></custom>
</mujoco>
