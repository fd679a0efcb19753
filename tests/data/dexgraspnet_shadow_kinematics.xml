<!-- The kinematic tree of DexGraspNet's Shadow hand (R. Wang, J. Zhang et al., ICRA 2023;
     grasp_generation/mjcf/shadow_hand_wrist_free.xml of its published code): body frames and
     joint axes only, for tests/datasets.rs. -->
<mujoco model="dexgraspnet shadow kinematics"><compiler angle="radian"/><worldbody>
<body name="palm"><geom size="0.01" contype="0" conaffinity="0"/>
 <body name="ffknuckle" pos="0.033 0 0.095"><joint name="robot0:FFJ3" axis="0 1 0"/><geom size="0.005" contype="0" conaffinity="0"/>
  <body name="ffproximal"><joint name="robot0:FFJ2" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
   <body name="ffmiddle" pos="0 0 0.045"><joint name="robot0:FFJ1" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
    <body name="ffdistal" pos="0 0 0.025"><joint name="robot0:FFJ0" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/></body></body></body></body>
 <body name="mfknuckle" pos="0.011 0 0.099"><joint name="robot0:MFJ3" axis="0 1 0"/><geom size="0.005" contype="0" conaffinity="0"/>
  <body name="mfproximal"><joint name="robot0:MFJ2" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
   <body name="mfmiddle" pos="0 0 0.045"><joint name="robot0:MFJ1" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
    <body name="mfdistal" pos="0 0 0.025"><joint name="robot0:MFJ0" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/></body></body></body></body>
 <body name="rfknuckle" pos="-0.011 0 0.095"><joint name="robot0:RFJ3" axis="0 1 0"/><geom size="0.005" contype="0" conaffinity="0"/>
  <body name="rfproximal"><joint name="robot0:RFJ2" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
   <body name="rfmiddle" pos="0 0 0.045"><joint name="robot0:RFJ1" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
    <body name="rfdistal" pos="0 0 0.025"><joint name="robot0:RFJ0" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/></body></body></body></body>
 <body name="lfmetacarpal" pos="-0.017 0 0.044"><joint name="robot0:LFJ4" axis="0.570977 0 0.820966"/><geom size="0.005" contype="0" conaffinity="0"/>
  <body name="lfknuckle" pos="-0.017 0 0.044"><joint name="robot0:LFJ3" axis="0 1 0"/><geom size="0.005" contype="0" conaffinity="0"/>
   <body name="lfproximal"><joint name="robot0:LFJ2" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
    <body name="lfmiddle" pos="0 0 0.045"><joint name="robot0:LFJ1" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
     <body name="lfdistal" pos="0 0 0.025"><joint name="robot0:LFJ0" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/></body></body></body></body></body>
 <body name="thbase" pos="0.034 -0.009 0.029" quat="0.923956 0 0.382499 0"><joint name="robot0:THJ4" axis="0 0 -1"/><geom size="0.005" contype="0" conaffinity="0"/>
  <body name="thproximal"><joint name="robot0:THJ3" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
   <body name="thhub" pos="0 0 0.038"><joint name="robot0:THJ2" axis="1 0 0"/><geom size="0.005" contype="0" conaffinity="0"/>
    <body name="thmiddle"><joint name="robot0:THJ1" axis="0 1 0"/><geom size="0.005" contype="0" conaffinity="0"/>
     <body name="thdistal" pos="0 0 0.032"><joint name="robot0:THJ0" axis="0 1 0"/><geom size="0.005" contype="0" conaffinity="0"/></body></body></body></body></body>
</body></worldbody></mujoco>
