<!--
  Shadow Dexterous Hand E, right hand, for tendongrasp: kinematics, primitive collision geometry,
  contact pads and the 2N antagonistic actuation of the metric. MuJoCo loads this file.

  Every number comes from the fact sheet hand-data.md (section numbers in the comments), which
  quotes the MuJoCo Menagerie model of the hand, the Shadow URDF (sr_common) and Shadow's
  documentation. Lengths in metres, angles in degrees, torques in N·m.

  Frames (§1.1): the palm frame has +z distal (along the fingers), +x radial (towards the thumb),
  +y dorsal; the palm faces -y and flexion (J1–J3 about +x) moves the fingers towards -y. Here
  the forearm is the file's world frame, unrotated, and WRJ2 sits at its origin.

  Actuation (§1.5): every degree of freedom is driven by one motor pulling two tendons, an
  antagonistic pair. Each tendon is an actuator here: `_pos` pulls the joint positive (flexion for
  J1–J3), `_neg` negative, each up to the joint's URDF effort limit (§1.2, the only joint torques
  Shadow publishes). J1 and J2 of each finger share one tendon pair (the fixed tendon J0, §1.4),
  which puts the same torque on both joints. The real hand keeps J1 ≤ J2, which MJCF cannot say;
  tendongrasp reads the `joint_inequalities` note below.
-->
<mujoco model="shadow_hand">
  <compiler angle="degree" autolimits="true"/>
  <custom>
    <text name="source" data="Shadow Dexterous Hand E (right), written from hand-data.md §1: kinematics and ranges [V], URDF effort limits as joint torque limits [V], primitive collision geometry from the drawing diameters [V]."/>
    <text name="joint_inequalities" data="rh_FFJ1 &lt;= rh_FFJ2; rh_MFJ1 &lt;= rh_MFJ2; rh_RFJ1 &lt;= rh_RFJ2; rh_LFJ1 &lt;= rh_LFJ2"/>
  </custom>
  <default>
    <geom contype="0" conaffinity="0" density="1000"/>
    <default class="collision">
      <geom contype="1" conaffinity="1" rgba="0.75 0.75 0.8 1"/>
    </default>
    <site size="0.002" rgba="0.9 0.2 0.2 1"/>
  </default>
  <worldbody>
    <body name="rh_forearm">
      <geom class="collision" type="cylinder" pos="0 0 -0.12" size="0.0675 0.1"/>  <!-- §1.3: forearm Ø135 -->
      <body name="rh_wrist">
        <inertial pos="0 0 0.017" mass="0.1" diaginertia="1e-5 1e-5 1e-5"/>  <!-- §1.3: wrist 0.1 kg; inertia an estimate [E] (simulation only, statics ignore it) -->
        <joint name="rh_WRJ2" axis="0 1 0" range="-30 10"/>  <!-- §1.2: WRJ2 (wrist yaw) axis (0,1,0), -30…10° -->
        <body name="rh_palm" pos="0 0 0.034">  <!-- §1.1, §1.3: palm origin on the WRJ1 axis, 34 mm distal of WRJ2 -->
          <joint name="rh_WRJ1" axis="1 0 0" range="-40 28"/>  <!-- §1.2: WRJ1 (wrist pitch) axis (1,0,0), -40…28° -->
          <!-- §1.3: palm 84 mm wide and 22 mm thick, up to the knuckles (z 95–99 mm); the little
               finger's metacarpal (x -33 mm) is its own body -->
          <geom class="collision" type="box" pos="0.010 0 0.0475" size="0.032 0.011 0.0475"/>
          <site name="palm_pad" pos="0.010 -0.011 0.05" zaxis="0 -1 0"/>
          <site name="palm_radial_side" pos="0.042 0 0.05" zaxis="1 0 0"/>
          <site name="grasp_site" pos="0 -0.035 0.09"/>  <!-- §1.1 -->
          <body name="rh_ffknuckle" pos="0.033 0 0.095">
            <!-- §1.3: FF knuckle (33, 0, 95) mm; §1.2: FFJ4 axis (0,-1,0) -->
            <joint name="rh_FFJ4" axis="0 -1 0" range="-20 20"/>  <!-- §1.2: J4 axis, range -20…20° -->
            <geom class="collision" type="sphere" size="0.010"/>  <!-- §1.3: knuckle sphere SØ20 -->
            <body name="rh_ffproximal">
              <joint name="rh_FFJ3" axis="1 0 0" range="-15 90"/>  <!-- §1.2: J3 (MCP) axis (1,0,0), -15…90°; J3 origin = J4 origin (§1.3) -->
              <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.045" size="0.009"/>  <!-- §1.3: proximal phalanx 45 mm; finger width 18 -->
              <site name="ff_proximal_pad" pos="0 -0.009 0.0225" zaxis="0 -1 0"/>
              <site name="ff_proximal_radial_side" pos="0.009 0 0.0225" zaxis="1 0 0"/>
              <site name="ff_proximal_ulnar_side" pos="-0.009 0 0.0225" zaxis="-1 0 0"/>
              <body name="rh_ffmiddle" pos="0 0 0.045">  <!-- §1.3: J3 → J2 45 mm -->
                <joint name="rh_FFJ2" axis="1 0 0" range="0 90"/>  <!-- §1.2: J2 (PIP) 0…90° -->
                <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.025" size="0.008"/>  <!-- §1.3: middle phalanx 25 mm; PIP joint Ø16.1 -->
                <site name="ff_middle_pad" pos="0 -0.008 0.0125" zaxis="0 -1 0"/>
                <site name="ff_middle_radial_side" pos="0.008 0 0.0125" zaxis="1 0 0"/>
                <site name="ff_middle_ulnar_side" pos="-0.008 0 0.0125" zaxis="-1 0 0"/>
                <body name="rh_ffdistal" pos="0 0 0.025">  <!-- §1.3: J2 → J1 25 mm -->
                  <joint name="rh_FFJ1" axis="1 0 0" range="0 90"/>  <!-- §1.2: J1 (DIP) 0…90° -->
                  <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.019" size="0.007"/>  <!-- §1.3: distal 26 mm to the tip (19 + radius 7); DIP joint Ø14.1 -->
                  <site name="ff_distal_pad" pos="0 -0.007 0.015" zaxis="0 -1 0"/>
                  <site name="ff_distal_radial_side" pos="0.007 0 0.015" zaxis="1 0 0"/>
                  <site name="ff_distal_ulnar_side" pos="-0.007 0 0.015" zaxis="-1 0 0"/>
                  <site name="rh_fftip" pos="0 0 0.026"/>  <!-- §1.3: J1 → tip 26 mm -->
                </body>
              </body>
            </body>
          </body>
          <body name="rh_mfknuckle" pos="0.011 0 0.099">
            <!-- §1.3: MF knuckle (11, 0, 99) mm; §1.2: MFJ4 axis (0,-1,0) -->
            <joint name="rh_MFJ4" axis="0 -1 0" range="-20 20"/>  <!-- §1.2: J4 axis, range -20…20° -->
            <geom class="collision" type="sphere" size="0.010"/>  <!-- §1.3: knuckle sphere SØ20 -->
            <body name="rh_mfproximal">
              <joint name="rh_MFJ3" axis="1 0 0" range="-15 90"/>  <!-- §1.2: J3 (MCP) axis (1,0,0), -15…90°; J3 origin = J4 origin (§1.3) -->
              <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.045" size="0.009"/>  <!-- §1.3: proximal phalanx 45 mm; finger width 18 -->
              <site name="mf_proximal_pad" pos="0 -0.009 0.0225" zaxis="0 -1 0"/>
              <site name="mf_proximal_radial_side" pos="0.009 0 0.0225" zaxis="1 0 0"/>
              <site name="mf_proximal_ulnar_side" pos="-0.009 0 0.0225" zaxis="-1 0 0"/>
              <body name="rh_mfmiddle" pos="0 0 0.045">  <!-- §1.3: J3 → J2 45 mm -->
                <joint name="rh_MFJ2" axis="1 0 0" range="0 90"/>  <!-- §1.2: J2 (PIP) 0…90° -->
                <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.025" size="0.008"/>  <!-- §1.3: middle phalanx 25 mm; PIP joint Ø16.1 -->
                <site name="mf_middle_pad" pos="0 -0.008 0.0125" zaxis="0 -1 0"/>
                <site name="mf_middle_radial_side" pos="0.008 0 0.0125" zaxis="1 0 0"/>
                <site name="mf_middle_ulnar_side" pos="-0.008 0 0.0125" zaxis="-1 0 0"/>
                <body name="rh_mfdistal" pos="0 0 0.025">  <!-- §1.3: J2 → J1 25 mm -->
                  <joint name="rh_MFJ1" axis="1 0 0" range="0 90"/>  <!-- §1.2: J1 (DIP) 0…90° -->
                  <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.019" size="0.007"/>  <!-- §1.3: distal 26 mm to the tip (19 + radius 7); DIP joint Ø14.1 -->
                  <site name="mf_distal_pad" pos="0 -0.007 0.015" zaxis="0 -1 0"/>
                  <site name="mf_distal_radial_side" pos="0.007 0 0.015" zaxis="1 0 0"/>
                  <site name="mf_distal_ulnar_side" pos="-0.007 0 0.015" zaxis="-1 0 0"/>
                  <site name="rh_mftip" pos="0 0 0.026"/>  <!-- §1.3: J1 → tip 26 mm -->
                </body>
              </body>
            </body>
          </body>
          <body name="rh_rfknuckle" pos="-0.011 0 0.095">
            <!-- §1.3: RF knuckle (-11, 0, 95) mm; §1.2: RFJ4 axis (0,1,0) -->
            <joint name="rh_RFJ4" axis="0 1 0" range="-20 20"/>  <!-- §1.2: J4 axis, range -20…20° -->
            <geom class="collision" type="sphere" size="0.010"/>  <!-- §1.3: knuckle sphere SØ20 -->
            <body name="rh_rfproximal">
              <joint name="rh_RFJ3" axis="1 0 0" range="-15 90"/>  <!-- §1.2: J3 (MCP) axis (1,0,0), -15…90°; J3 origin = J4 origin (§1.3) -->
              <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.045" size="0.009"/>  <!-- §1.3: proximal phalanx 45 mm; finger width 18 -->
              <site name="rf_proximal_pad" pos="0 -0.009 0.0225" zaxis="0 -1 0"/>
              <site name="rf_proximal_radial_side" pos="0.009 0 0.0225" zaxis="1 0 0"/>
              <site name="rf_proximal_ulnar_side" pos="-0.009 0 0.0225" zaxis="-1 0 0"/>
              <body name="rh_rfmiddle" pos="0 0 0.045">  <!-- §1.3: J3 → J2 45 mm -->
                <joint name="rh_RFJ2" axis="1 0 0" range="0 90"/>  <!-- §1.2: J2 (PIP) 0…90° -->
                <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.025" size="0.008"/>  <!-- §1.3: middle phalanx 25 mm; PIP joint Ø16.1 -->
                <site name="rf_middle_pad" pos="0 -0.008 0.0125" zaxis="0 -1 0"/>
                <site name="rf_middle_radial_side" pos="0.008 0 0.0125" zaxis="1 0 0"/>
                <site name="rf_middle_ulnar_side" pos="-0.008 0 0.0125" zaxis="-1 0 0"/>
                <body name="rh_rfdistal" pos="0 0 0.025">  <!-- §1.3: J2 → J1 25 mm -->
                  <joint name="rh_RFJ1" axis="1 0 0" range="0 90"/>  <!-- §1.2: J1 (DIP) 0…90° -->
                  <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.019" size="0.007"/>  <!-- §1.3: distal 26 mm to the tip (19 + radius 7); DIP joint Ø14.1 -->
                  <site name="rf_distal_pad" pos="0 -0.007 0.015" zaxis="0 -1 0"/>
                  <site name="rf_distal_radial_side" pos="0.007 0 0.015" zaxis="1 0 0"/>
                  <site name="rf_distal_ulnar_side" pos="-0.007 0 0.015" zaxis="-1 0 0"/>
                  <site name="rh_rftip" pos="0 0 0.026"/>  <!-- §1.3: J1 → tip 26 mm -->
                </body>
              </body>
            </body>
          </body>
          <body name="rh_lfmetacarpal" pos="-0.033 0 0.02071">  <!-- §1.3: LFJ5 origin (-33, 0, 20.71) mm -->
            <joint name="rh_LFJ5" axis="0.573576 0 0.819152" range="0 45"/>  <!-- §1.2: LFJ5 (palm curl) axis, 0…45° -->
            <geom class="collision" type="box" pos="0 0 0.033" size="0.011 0.011 0.033"/>  <!-- §1.3: metacarpal 65.79 mm, palm thickness 22 -->
            <site name="lf_metacarpal_pad" pos="0 -0.011 0.033" zaxis="0 -1 0"/>
            <site name="lf_metacarpal_ulnar_side" pos="-0.011 0 0.033" zaxis="-1 0 0"/>
            <body name="rh_lfknuckle" pos="0 0 0.06579">
              <!-- §1.3: LF knuckle 65.79 mm along the metacarpal, at (-33, 0, 86.5) mm at q = 0; §1.2: LFJ4 axis (0,1,0) -->
              <joint name="rh_LFJ4" axis="0 1 0" range="-20 20"/>  <!-- §1.2: J4 axis, range -20…20° -->
              <geom class="collision" type="sphere" size="0.010"/>  <!-- §1.3: knuckle sphere SØ20 -->
              <body name="rh_lfproximal">
                <joint name="rh_LFJ3" axis="1 0 0" range="-15 90"/>  <!-- §1.2: J3 (MCP) axis (1,0,0), -15…90°; J3 origin = J4 origin (§1.3) -->
                <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.045" size="0.009"/>  <!-- §1.3: proximal phalanx 45 mm; finger width 18 -->
                <site name="lf_proximal_pad" pos="0 -0.009 0.0225" zaxis="0 -1 0"/>
                <site name="lf_proximal_radial_side" pos="0.009 0 0.0225" zaxis="1 0 0"/>
                <site name="lf_proximal_ulnar_side" pos="-0.009 0 0.0225" zaxis="-1 0 0"/>
                <body name="rh_lfmiddle" pos="0 0 0.045">  <!-- §1.3: J3 → J2 45 mm -->
                  <joint name="rh_LFJ2" axis="1 0 0" range="0 90"/>  <!-- §1.2: J2 (PIP) 0…90° -->
                  <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.025" size="0.008"/>  <!-- §1.3: middle phalanx 25 mm; PIP joint Ø16.1 -->
                  <site name="lf_middle_pad" pos="0 -0.008 0.0125" zaxis="0 -1 0"/>
                  <site name="lf_middle_radial_side" pos="0.008 0 0.0125" zaxis="1 0 0"/>
                  <site name="lf_middle_ulnar_side" pos="-0.008 0 0.0125" zaxis="-1 0 0"/>
                  <body name="rh_lfdistal" pos="0 0 0.025">  <!-- §1.3: J2 → J1 25 mm -->
                    <joint name="rh_LFJ1" axis="1 0 0" range="0 90"/>  <!-- §1.2: J1 (DIP) 0…90° -->
                    <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.019" size="0.007"/>  <!-- §1.3: distal 26 mm to the tip (19 + radius 7); DIP joint Ø14.1 -->
                    <site name="lf_distal_pad" pos="0 -0.007 0.015" zaxis="0 -1 0"/>
                    <site name="lf_distal_radial_side" pos="0.007 0 0.015" zaxis="1 0 0"/>
                    <site name="lf_distal_ulnar_side" pos="-0.007 0 0.015" zaxis="-1 0 0"/>
                    <site name="rh_lftip" pos="0 0 0.026"/>  <!-- §1.3: J1 → tip 26 mm -->
                  </body>
                </body>
              </body>
            </body>
          </body>
          <!-- §1.3: thumb base at (34, -8.58, 29) mm, its frame turned 45° about the palm y axis -->
          <body name="rh_thbase" pos="0.034 -0.00858 0.029" quat="0.92388 0 0.382683 0">
            <joint name="rh_THJ5" axis="0 0 -1" range="-60 60"/>  <!-- §1.2: THJ5 (base rotation) axis (0,0,-1), -60…60° -->
            <geom class="collision" type="sphere" size="0.013"/>  <!-- §1.3: thumb base SØ26 -->
            <body name="rh_thproximal">
              <joint name="rh_THJ4" axis="1 0 0" range="0 70"/>  <!-- §1.2: THJ4 axis (1,0,0), 0…70° -->
              <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.038" size="0.011"/>  <!-- §1.3: THJ4 → THJ3 38 mm; MP/hub Ø22 -->
              <site name="th_proximal_pad" pos="0 -0.011 0.019" zaxis="0 -1 0"/>
              <site name="th_proximal_a_side" pos="0.011 0 0.019" zaxis="1 0 0"/>
              <site name="th_proximal_b_side" pos="-0.011 0 0.019" zaxis="-1 0 0"/>
              <body name="rh_thhub" pos="0 0 0.038">
                <inertial pos="0 0 0" mass="0.005" diaginertia="1e-7 1e-7 1e-7"/>  <!-- §1.3: thhub 0.005 kg; inertia [E] -->
                <joint name="rh_THJ3" axis="1 0 0" range="-12 12"/>  <!-- §1.2: THJ3 (hub) axis (1,0,0), -12…12° -->
                <body name="rh_thmiddle">
                  <joint name="rh_THJ2" axis="0 -1 0" range="-40 40"/>  <!-- §1.2: THJ2 axis (0,-1,0), -40…40° -->
                  <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.032" size="0.010"/>  <!-- §1.3: THJ2 → THJ1 32 mm -->
                  <site name="th_middle_pad" pos="-0.01 0 0.016" zaxis="-1 0 0"/>
                  <site name="th_middle_a_side" pos="0 -0.01 0.016" zaxis="0 -1 0"/>
                  <site name="th_middle_b_side" pos="0 0.01 0.016" zaxis="0 1 0"/>
                  <!-- §1.2: the distal frame is turned -90° about z; THJ1 about its x = (0,-1,0) in the palm -->
                  <body name="rh_thdistal" pos="0 0 0.032" quat="0.707107 0 0 -0.707107">
                    <joint name="rh_THJ1" axis="1 0 0" range="-15 90"/>  <!-- §1.2: THJ1 -15…90° -->
                    <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.0185" size="0.009"/>  <!-- §1.3: THJ1 → tip 27.5 mm (18.5 + radius 9); IP Ø18 -->
                    <site name="th_distal_pad" pos="0 -0.009 0.015" zaxis="0 -1 0"/>
                    <site name="th_distal_a_side" pos="0.009 0 0.015" zaxis="1 0 0"/>
                    <site name="th_distal_b_side" pos="-0.009 0 0.015" zaxis="-1 0 0"/>
                    <site name="rh_thtip" pos="0 0 0.0275"/>  <!-- §1.3: thumb tip 27.5 mm -->
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <!-- §1.4: J0 = J1 + J2, one tendon on both joints with moment arm 1 (as in the Menagerie MJCF) -->
    <fixed name="rh_FFJ0"><joint joint="rh_FFJ2" coef="1"/><joint joint="rh_FFJ1" coef="1"/></fixed>
    <fixed name="rh_MFJ0"><joint joint="rh_MFJ2" coef="1"/><joint joint="rh_MFJ1" coef="1"/></fixed>
    <fixed name="rh_RFJ0"><joint joint="rh_RFJ2" coef="1"/><joint joint="rh_RFJ1" coef="1"/></fixed>
    <fixed name="rh_LFJ0"><joint joint="rh_LFJ2" coef="1"/><joint joint="rh_LFJ1" coef="1"/></fixed>
  </tendon>
  <actuator>
    <!-- One antagonistic tendon pair per driven DOF (§1.5, 2N design); force limits = URDF effort (§1.2) -->
    <motor name="rh_A_WRJ2_pos" joint="rh_WRJ2" gear="1" ctrlrange="0 10" forcerange="0 10"/>  <!-- §1.2: WRJ2 effort 10 -->
    <motor name="rh_A_WRJ2_neg" joint="rh_WRJ2" gear="1" ctrlrange="-10 0" forcerange="-10 0"/>
    <motor name="rh_A_WRJ1_pos" joint="rh_WRJ1" gear="1" ctrlrange="0 30" forcerange="0 30"/>  <!-- §1.2: WRJ1 effort 30 -->
    <motor name="rh_A_WRJ1_neg" joint="rh_WRJ1" gear="1" ctrlrange="-30 0" forcerange="-30 0"/>
    <motor name="rh_A_FFJ4_pos" joint="rh_FFJ4" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: FFJ4 effort 2 -->
    <motor name="rh_A_FFJ4_neg" joint="rh_FFJ4" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_FFJ3_pos" joint="rh_FFJ3" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: FFJ3 effort 2 -->
    <motor name="rh_A_FFJ3_neg" joint="rh_FFJ3" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_FFJ0_pos" tendon="rh_FFJ0" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2, §1.4: J1/J2 effort 2, one pair for both -->
    <motor name="rh_A_FFJ0_neg" tendon="rh_FFJ0" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_MFJ4_pos" joint="rh_MFJ4" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: MFJ4 effort 2 -->
    <motor name="rh_A_MFJ4_neg" joint="rh_MFJ4" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_MFJ3_pos" joint="rh_MFJ3" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: MFJ3 effort 2 -->
    <motor name="rh_A_MFJ3_neg" joint="rh_MFJ3" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_MFJ0_pos" tendon="rh_MFJ0" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2, §1.4: J1/J2 effort 2, one pair for both -->
    <motor name="rh_A_MFJ0_neg" tendon="rh_MFJ0" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_RFJ4_pos" joint="rh_RFJ4" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: RFJ4 effort 2 -->
    <motor name="rh_A_RFJ4_neg" joint="rh_RFJ4" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_RFJ3_pos" joint="rh_RFJ3" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: RFJ3 effort 2 -->
    <motor name="rh_A_RFJ3_neg" joint="rh_RFJ3" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_RFJ0_pos" tendon="rh_RFJ0" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2, §1.4: J1/J2 effort 2, one pair for both -->
    <motor name="rh_A_RFJ0_neg" tendon="rh_RFJ0" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_LFJ4_pos" joint="rh_LFJ4" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: LFJ4 effort 2 -->
    <motor name="rh_A_LFJ4_neg" joint="rh_LFJ4" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_LFJ3_pos" joint="rh_LFJ3" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: LFJ3 effort 2 -->
    <motor name="rh_A_LFJ3_neg" joint="rh_LFJ3" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_LFJ0_pos" tendon="rh_LFJ0" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2, §1.4: J1/J2 effort 2, one pair for both -->
    <motor name="rh_A_LFJ0_neg" tendon="rh_LFJ0" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_LFJ5_pos" joint="rh_LFJ5" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: LFJ5 effort 2 -->
    <motor name="rh_A_LFJ5_neg" joint="rh_LFJ5" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_THJ5_pos" joint="rh_THJ5" gear="1" ctrlrange="0 5" forcerange="0 5"/>  <!-- §1.2: THJ5 effort 5 -->
    <motor name="rh_A_THJ5_neg" joint="rh_THJ5" gear="1" ctrlrange="-5 0" forcerange="-5 0"/>
    <motor name="rh_A_THJ4_pos" joint="rh_THJ4" gear="1" ctrlrange="0 3" forcerange="0 3"/>  <!-- §1.2: THJ4 effort 3 -->
    <motor name="rh_A_THJ4_neg" joint="rh_THJ4" gear="1" ctrlrange="-3 0" forcerange="-3 0"/>
    <motor name="rh_A_THJ3_pos" joint="rh_THJ3" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: THJ3 effort 2 -->
    <motor name="rh_A_THJ3_neg" joint="rh_THJ3" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_THJ2_pos" joint="rh_THJ2" gear="1" ctrlrange="0 2" forcerange="0 2"/>  <!-- §1.2: THJ2 effort 2 -->
    <motor name="rh_A_THJ2_neg" joint="rh_THJ2" gear="1" ctrlrange="-2 0" forcerange="-2 0"/>
    <motor name="rh_A_THJ1_pos" joint="rh_THJ1" gear="1" ctrlrange="0 1" forcerange="0 1"/>  <!-- §1.2: THJ1 effort 1 -->
    <motor name="rh_A_THJ1_neg" joint="rh_THJ1" gear="1" ctrlrange="-1 0" forcerange="-1 0"/>
  </actuator>
  <!-- The primitive geoms of a knuckle overlap where the links meet (the palm box reaches past the joints; MuJoCo's parent filter does not apply to bodies fixed to the world, nor to a grandparent): these pairs touch at every pose, so they are excluded from collisions, as Menagerie's model excludes rh_thproximal/rh_thmiddle. -->
  <contact>
    <exclude body1="rh_palm" body2="rh_ffproximal"/>
    <exclude body1="rh_palm" body2="rh_mfproximal"/>
    <exclude body1="rh_palm" body2="rh_rfproximal"/>
    <exclude body1="rh_palm" body2="rh_lfknuckle"/>
    <exclude body1="rh_palm" body2="rh_lfproximal"/>
    <exclude body1="rh_lfmetacarpal" body2="rh_lfproximal"/>
    <exclude body1="rh_palm" body2="rh_thproximal"/>
    <exclude body1="rh_thproximal" body2="rh_thmiddle"/>
  </contact>
</mujoco>
