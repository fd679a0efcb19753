<!--
  The human hand model of Fu & Pollard (IROS 2006) for tendongrasp, right hand: the thumb with
  8 tendons (Valero-Cuevas, Johanson & Towles 2003), the index finger with 7 (Valero-Cuevas,
  Zajac & Burgar 1998) and the middle finger with 6, plus a ring and little finger with
  joints and geometry but no tendons (no moment arms for them are in the data). MuJoCo loads it.

  Every number comes from the fact sheet hand-data.md (section numbers and trust tags in the
  comments: [V] read from the primary source, [D] derived from it, [M] read from a simulation
  model, [E] an assumption). Lengths in metres (moment arms quoted in mm), angles in degrees,
  forces in N.

  Frames: as the Shadow hand's palm (hand-data.md §1.1): +z distal, +x radial (towards the
  thumb), +y dorsal; the palm faces -y. The palm layout (knuckle positions, thumb base) is
  the Shadow hand's (§1.3) [E]: the data has no human palm geometry.

  Tendons: each is a fixed tendon whose coefficients are minus its moment arms,
  L = -Σ r_j q_j (a tendon with a positive moment arm shortens as the joint turns positive),
  driven by a muscle that only pulls, with force up to its maximal force F0. A muscle of
  tension T then puts the torque r_j T on joint j: τ = Σ r T.

  The index finger's extensor mechanism (§2.1) is reduced to effective moment arms [E]: EIP,
  EDC, LUM and PI reach the PIP and DIP only through the proximal slip (PIP moment arm -2.75 mm)
  and the terminal slip (DIP -1.50 mm); each of them sends half its tension to each slip, the
  nominal model's 50 % central-band share applied to all four, so each gets -1.375 mm at the
  PIP and -0.75 mm at the DIP. The flat-net equilibrium of the rhombus is not solved.

  The thumb's extensor mechanism at the MP (§3) is reduced the same way [E]: ADD and APB, which
  the source lets act at the IP through the hood over EPL, get IP moment arms equal to EPL's
  (-5.2 mm) times the projection of their slips onto EPL (cos 35° for ADD's oblique head; half of
  APB's tension in its medial slip, cos 30°).
-->
<mujoco model="human_hand">
  <compiler angle="degree" autolimits="true"/>
  <custom>
    <text name="source" data="Fu and Pollard human hand: thumb 8 tendons (Valero-Cuevas et al. 2003 [V]), index 7 (Valero-Cuevas et al. 1998 [V], extensor mechanism reduced to effective moment arms [E]), middle 6 (MyoHand estimates [M]); written from hand-data.md §2–§5."/>
    <text name="model_derived" data="middle finger: moment arms and maximal forces of middle_FDP, middle_FDS, middle_EDC, middle_LUM, middle_DI2, middle_DI3 are MyoHand model-derived estimates (hand-data.md §5.1, §5.3 posture B [M]), not primary data; its segment lengths are MyoHand values (§5.2 [M])."/>
    <text name="no_tendons" data="ring and little fingers: joints and geometry only; the data has no moment arms for them, so they cannot push."/>
  </custom>
  <default>
    <geom contype="0" conaffinity="0" density="1000"/>
    <default class="collision">
      <geom contype="1" conaffinity="1" rgba="0.85 0.7 0.6 1"/>
    </default>
    <site size="0.002" rgba="0.9 0.2 0.2 1"/>
  </default>
  <worldbody>
    <body name="palm">
      <!-- §1.3 [E]: the Shadow palm, 84 mm wide and 22 mm thick, wrist to knuckles -->
      <geom class="collision" type="box" pos="0 0 0.0475" size="0.042 0.011 0.0475"/>
      <site name="palm_pad" pos="0 -0.011 0.05" zaxis="0 -1 0"/>
      <site name="palm_radial_side" pos="0.042 0 0.05" zaxis="1 0 0"/>
      <body name="index_proximal" pos="0.033 0 0.095">
        <!-- MCP: ab/adduction then flexion, perpendicular hinges through one point (§2 kinematics) -->
        <joint name="index_mcp_abduction" axis="0 1 0" range="-15 15"/>  <!-- + = radial (towards the thumb); §5.2 [M]: MyoHand mcp abduction -15…15° -->
        <joint name="index_mcp_flexion" axis="1 0 0" range="0 90"/>  <!-- + = flexion; §5.2 [M]: MyoHand 0…90° -->
        <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.05" size="0.009"/>  <!-- §2.3 [V]: An et al. 1979 phalanx proximal 50 mm -->
        <site name="index_proximal_pad" pos="0 -0.009 0.025" zaxis="0 -1 0"/>
        <site name="index_proximal_radial_side" pos="0.009 0 0.025" zaxis="1 0 0"/>
        <site name="index_proximal_ulnar_side" pos="-0.009 0 0.025" zaxis="-1 0 0"/>
        <body name="index_middle" pos="0 0 0.05">
          <joint name="index_pip_flexion" axis="1 0 0" range="0 90"/>  <!-- §5.2 [M]: MyoHand 0…90° -->
          <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.031" size="0.008"/>  <!-- §2.3 [V]: An et al. 1979 phalanx middle 31 mm -->
          <site name="index_middle_pad" pos="0 -0.008 0.0155" zaxis="0 -1 0"/>
          <site name="index_middle_radial_side" pos="0.008 0 0.0155" zaxis="1 0 0"/>
          <site name="index_middle_ulnar_side" pos="-0.008 0 0.0155" zaxis="-1 0 0"/>
          <body name="index_distal" pos="0 0 0.031">
            <joint name="index_dip_flexion" axis="1 0 0" range="0 90"/>  <!-- §5.2 [M]: MyoHand 0…90° -->
            <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.009" size="0.007"/>  <!-- §2.3 [V]: An et al. 1979 phalanx distal 16 mm (tip = end + radius 7) -->
            <site name="index_distal_pad" pos="0 -0.007 0.009" zaxis="0 -1 0"/>
            <site name="index_distal_radial_side" pos="0.007 0 0.009" zaxis="1 0 0"/>
            <site name="index_distal_ulnar_side" pos="-0.007 0 0.009" zaxis="-1 0 0"/>
            <site name="index_tip" pos="0 0 0.016"/>
          </body>
        </body>
      </body>
      <body name="middle_proximal" pos="0.011 0 0.099">
        <!-- MCP: ab/adduction then flexion, perpendicular hinges through one point (§2 kinematics) -->
        <joint name="middle_mcp_abduction" axis="0 1 0" range="-15 15"/>  <!-- + = radial (towards the thumb); §5.2 [M]: MyoHand mcp abduction -15…15° -->
        <joint name="middle_mcp_flexion" axis="1 0 0" range="0 90"/>  <!-- + = flexion; §5.2 [M]: MyoHand 0…90° -->
        <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.04468" size="0.009"/>  <!-- §5.2 [M]: MyoHand middle finger proximal 44.68 mm -->
        <site name="middle_proximal_pad" pos="0 -0.009 0.02234" zaxis="0 -1 0"/>
        <site name="middle_proximal_radial_side" pos="0.009 0 0.02234" zaxis="1 0 0"/>
        <site name="middle_proximal_ulnar_side" pos="-0.009 0 0.02234" zaxis="-1 0 0"/>
        <body name="middle_middle" pos="0 0 0.04468">
          <joint name="middle_pip_flexion" axis="1 0 0" range="0 90"/>  <!-- §5.2 [M]: MyoHand 0…90° -->
          <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.02914" size="0.008"/>  <!-- §5.2 [M]: MyoHand middle finger middle 29.14 mm -->
          <site name="middle_middle_pad" pos="0 -0.008 0.01457" zaxis="0 -1 0"/>
          <site name="middle_middle_radial_side" pos="0.008 0 0.01457" zaxis="1 0 0"/>
          <site name="middle_middle_ulnar_side" pos="-0.008 0 0.01457" zaxis="-1 0 0"/>
          <body name="middle_distal" pos="0 0 0.02914">
            <joint name="middle_dip_flexion" axis="1 0 0" range="0 90"/>  <!-- §5.2 [M]: MyoHand 0…90° -->
            <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.01213" size="0.007"/>  <!-- §5.2 [M]: MyoHand middle finger distal 19.13 mm (tip = end + radius 7) -->
            <site name="middle_distal_pad" pos="0 -0.007 0.011" zaxis="0 -1 0"/>
            <site name="middle_distal_radial_side" pos="0.007 0 0.011" zaxis="1 0 0"/>
            <site name="middle_distal_ulnar_side" pos="-0.007 0 0.011" zaxis="-1 0 0"/>
            <site name="middle_tip" pos="0 0 0.01913"/>
          </body>
        </body>
      </body>
      <body name="ring_proximal" pos="-0.011 0 0.095">
        <!-- MCP: ab/adduction then flexion, perpendicular hinges through one point (§2 kinematics) -->
        <joint name="ring_mcp_abduction" axis="0 1 0" range="-15 15"/>  <!-- + = radial (towards the thumb); §5.2 [M]: MyoHand mcp abduction -15…15° -->
        <joint name="ring_mcp_flexion" axis="1 0 0" range="0 90"/>  <!-- + = flexion; §5.2 [M]: MyoHand 0…90° -->
        <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.04468" size="0.009"/>  <!-- [E] as the middle finger (§5.2 [M]) proximal 44.68 mm -->
        <site name="ring_proximal_pad" pos="0 -0.009 0.02234" zaxis="0 -1 0"/>
        <site name="ring_proximal_radial_side" pos="0.009 0 0.02234" zaxis="1 0 0"/>
        <site name="ring_proximal_ulnar_side" pos="-0.009 0 0.02234" zaxis="-1 0 0"/>
        <body name="ring_middle" pos="0 0 0.04468">
          <joint name="ring_pip_flexion" axis="1 0 0" range="0 90"/>  <!-- §5.2 [M]: MyoHand 0…90° -->
          <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.02914" size="0.008"/>  <!-- [E] as the middle finger (§5.2 [M]) middle 29.14 mm -->
          <site name="ring_middle_pad" pos="0 -0.008 0.01457" zaxis="0 -1 0"/>
          <site name="ring_middle_radial_side" pos="0.008 0 0.01457" zaxis="1 0 0"/>
          <site name="ring_middle_ulnar_side" pos="-0.008 0 0.01457" zaxis="-1 0 0"/>
          <body name="ring_distal" pos="0 0 0.02914">
            <joint name="ring_dip_flexion" axis="1 0 0" range="0 90"/>  <!-- §5.2 [M]: MyoHand 0…90° -->
            <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.01213" size="0.007"/>  <!-- [E] as the middle finger (§5.2 [M]) distal 19.13 mm (tip = end + radius 7) -->
            <site name="ring_distal_pad" pos="0 -0.007 0.011" zaxis="0 -1 0"/>
            <site name="ring_distal_radial_side" pos="0.007 0 0.011" zaxis="1 0 0"/>
            <site name="ring_distal_ulnar_side" pos="-0.007 0 0.011" zaxis="-1 0 0"/>
            <site name="ring_tip" pos="0 0 0.01913"/>
          </body>
        </body>
      </body>
      <body name="little_proximal" pos="-0.033 0 0.0865">
        <!-- MCP: ab/adduction then flexion, perpendicular hinges through one point (§2 kinematics) -->
        <joint name="little_mcp_abduction" axis="0 1 0" range="-15 15"/>  <!-- + = radial (towards the thumb); §5.2 [M]: MyoHand mcp abduction -15…15° -->
        <joint name="little_mcp_flexion" axis="1 0 0" range="0 90"/>  <!-- + = flexion; §5.2 [M]: MyoHand 0…90° -->
        <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.04468" size="0.009"/>  <!-- [E] as the middle finger (§5.2 [M]) proximal 44.68 mm -->
        <site name="little_proximal_pad" pos="0 -0.009 0.02234" zaxis="0 -1 0"/>
        <site name="little_proximal_radial_side" pos="0.009 0 0.02234" zaxis="1 0 0"/>
        <site name="little_proximal_ulnar_side" pos="-0.009 0 0.02234" zaxis="-1 0 0"/>
        <body name="little_middle" pos="0 0 0.04468">
          <joint name="little_pip_flexion" axis="1 0 0" range="0 90"/>  <!-- §5.2 [M]: MyoHand 0…90° -->
          <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.02914" size="0.008"/>  <!-- [E] as the middle finger (§5.2 [M]) middle 29.14 mm -->
          <site name="little_middle_pad" pos="0 -0.008 0.01457" zaxis="0 -1 0"/>
          <site name="little_middle_radial_side" pos="0.008 0 0.01457" zaxis="1 0 0"/>
          <site name="little_middle_ulnar_side" pos="-0.008 0 0.01457" zaxis="-1 0 0"/>
          <body name="little_distal" pos="0 0 0.02914">
            <joint name="little_dip_flexion" axis="1 0 0" range="0 90"/>  <!-- §5.2 [M]: MyoHand 0…90° -->
            <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.01213" size="0.007"/>  <!-- [E] as the middle finger (§5.2 [M]) distal 19.13 mm (tip = end + radius 7) -->
            <site name="little_distal_pad" pos="0 -0.007 0.011" zaxis="0 -1 0"/>
            <site name="little_distal_radial_side" pos="0.007 0 0.011" zaxis="1 0 0"/>
            <site name="little_distal_ulnar_side" pos="-0.007 0 0.011" zaxis="-1 0 0"/>
            <site name="little_tip" pos="0 0 0.01913"/>
          </body>
        </body>
      </body>
      <!-- Thumb (§3): five hinges, from the trapezium: CMC flexion, CMC abduction, (metacarpal), MP
           abduction, MP flexion, (proximal phalanx), IP flexion; the CMC pair and the MP pair are
           perpendicular and intersecting, all flexion axes parallel and all abduction axes parallel
           (Fig. 3 [V]). The base sits where the Shadow thumb does, (34, -8.58, 29) mm, its frame
           turned 45° about y so that the thumb points distally and radially (§1.3) [E]. Flexion turns
           about -y (the tip moves ulnarly, across the palm), abduction about +x of that frame (the
           tip moves palmarly). -->
      <body name="thumb_metacarpal" pos="0.034 -0.00858 0.029" quat="0.92388 0 0.382683 0">
        <joint name="thumb_cmc_flexion" axis="0 -1 0" range="-40.1 44.7"/>  <!-- + = flexion; §5.2 [M]: MyoHand cmc_flexion range -44.7…40.1 with + = palmar-ulnar, taken with flexion + and reversed -->
        <joint name="thumb_cmc_abduction" axis="1 0 0" range="-28.6 44.7"/>  <!-- + = abduction; §5.2 [M]: MyoHand cmc_abduction -28.6…44.7° -->
        <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.0529" size="0.011"/>  <!-- §3.2 [V]: metacarpal 52.9 mm -->
        <site name="thumb_metacarpal_pad" pos="-0.011 0 0.026" zaxis="-1 0 0"/>
        <site name="thumb_metacarpal_palmar_side" pos="0 -0.011 0.026" zaxis="0 -1 0"/>
        <body name="thumb_proximal" pos="0 0 0.0529">
          <joint name="thumb_mp_abduction" axis="1 0 0" range="-15 15"/>  <!-- + = abduction; [E]: MyoHand has no MP abduction (§5), ±15° assumed -->
          <joint name="thumb_mp_flexion" axis="0 -1 0" range="-40 45"/>  <!-- + = flexion; §5.2 [M]: MyoHand mp_flexion -45…40° with + = extension, reversed -->
          <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.0403" size="0.010"/>  <!-- §3.2 [V]: proximal phalanx 40.3 mm -->
          <site name="thumb_proximal_pad" pos="-0.010 0 0.02" zaxis="-1 0 0"/>
          <site name="thumb_proximal_palmar_side" pos="0 -0.010 0.02" zaxis="0 -1 0"/>
          <site name="thumb_proximal_dorsal_side" pos="0 0.010 0.02" zaxis="0 1 0"/>
          <body name="thumb_distal" pos="0 0 0.0403">
            <joint name="thumb_ip_flexion" axis="0 -1 0" range="-25 75"/>  <!-- + = flexion; §5.2 [M]: MyoHand ip_flexion -75…25° with + = extension, reversed -->
            <geom class="collision" type="capsule" fromto="0 0 0 0 0 0.0227" size="0.008"/>  <!-- §3.2 [V]: distal phalanx 30.7 mm (22.7 + radius 8) -->
            <site name="thumb_distal_pad" pos="-0.008 0 0.017" zaxis="-1 0 0"/>
            <site name="thumb_distal_palmar_side" pos="0 -0.008 0.017" zaxis="0 -1 0"/>
            <site name="thumb_distal_dorsal_side" pos="0 0.008 0.017" zaxis="0 1 0"/>
            <site name="thumb_tip" pos="0 0 0.0307"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <!-- thumb_FPB: §3.1 [V] key-pinch moment arms (CMC flex, CMC abd, MP flex, MP abd, IP); §3.2 [D] F0 23.4 -->
    <fixed name="thumb_FPB"><joint joint="thumb_cmc_flexion" coef="-0.0135"/><joint joint="thumb_cmc_abduction" coef="-0.0105"/><joint joint="thumb_mp_flexion" coef="-0.0053"/><joint joint="thumb_mp_abduction" coef="-0.0087"/></fixed>
    <!-- thumb_ADD: §3.1 [V] key-pinch moment arms (CMC flex, CMC abd, MP flex, MP abd, IP); §3.2 [D] F0 141.6;
         IP through the extensor hood [E]: the oblique head's projection onto EPL (α = 35°, §3) at EPL's IP moment arm, -5.2 cos 35° = -4.26 mm -->
    <fixed name="thumb_ADD"><joint joint="thumb_cmc_flexion" coef="-0.032"/><joint joint="thumb_cmc_abduction" coef="0.0188"/><joint joint="thumb_mp_flexion" coef="-0.0049"/><joint joint="thumb_mp_abduction" coef="0.005"/><joint joint="thumb_ip_flexion" coef="0.00426"/></fixed>
    <!-- thumb_APB: §3.1 [V] key-pinch moment arms (CMC flex, CMC abd, MP flex, MP abd, IP); §3.2 [D] F0 24.1;
         IP through the extensor hood [E]: half its tension in the medial slip, projected onto EPL (γ = 30°, §3), -5.2 cos 30° / 2 = -2.25 mm -->
    <fixed name="thumb_APB"><joint joint="thumb_cmc_flexion" coef="-0.00393"/><joint joint="thumb_cmc_abduction" coef="-0.0165"/><joint joint="thumb_mp_flexion" coef="-0.0007"/><joint joint="thumb_mp_abduction" coef="-0.0111"/><joint joint="thumb_ip_flexion" coef="0.00225"/></fixed>
    <!-- thumb_OPP: §3.1 [V] key-pinch moment arms (CMC flex, CMC abd, MP flex, MP abd, IP); §3.2 [D] F0 36.1 -->
    <fixed name="thumb_OPP"><joint joint="thumb_cmc_flexion" coef="-0.0129"/><joint joint="thumb_cmc_abduction" coef="-0.0048"/></fixed>
    <!-- thumb_FPL: §3.1 [V] key-pinch moment arms (CMC flex, CMC abd, MP flex, MP abd, IP); §3.2 [D] F0 73.6 -->
    <fixed name="thumb_FPL"><joint joint="thumb_cmc_flexion" coef="-0.0143"/><joint joint="thumb_cmc_abduction" coef="-0.0002"/><joint joint="thumb_mp_flexion" coef="-0.0109"/><joint joint="thumb_mp_abduction" coef="0.0001"/><joint joint="thumb_ip_flexion" coef="-0.008"/></fixed>
    <!-- thumb_EPB: §3.1 [V] key-pinch moment arms (CMC flex, CMC abd, MP flex, MP abd, IP); §3.2 [D] F0 16.6 -->
    <fixed name="thumb_EPB"><joint joint="thumb_cmc_flexion" coef="0.013"/><joint joint="thumb_cmc_abduction" coef="-0.0032"/><joint joint="thumb_mp_flexion" coef="0.0086"/><joint joint="thumb_mp_abduction" coef="-0.0014"/></fixed>
    <!-- thumb_EPL: §3.1 [V] key-pinch moment arms (CMC flex, CMC abd, MP flex, MP abd, IP); §3.2 [D] F0 34.7 -->
    <fixed name="thumb_EPL"><joint joint="thumb_cmc_flexion" coef="0.00807"/><joint joint="thumb_cmc_abduction" coef="0.0095"/><joint joint="thumb_mp_flexion" coef="0.0093"/><joint joint="thumb_mp_abduction" coef="0.0044"/><joint joint="thumb_ip_flexion" coef="0.0052"/></fixed>
    <!-- thumb_APL: §3.1 [V] key-pinch moment arms (CMC flex, CMC abd, MP flex, MP abd, IP); §3.2 [D] F0 68.3 -->
    <fixed name="thumb_APL"><joint joint="thumb_cmc_flexion" coef="0.00717"/><joint joint="thumb_cmc_abduction" coef="-0.0105"/></fixed>
    <!-- index_FDP: §2.1 [V] nominal; adduction moment arm 2.9 reversed to radial +; §2.2 [D] F0 nominal 143.5 -->
    <fixed name="index_FDP"><joint joint="index_mcp_abduction" coef="0.0029"/><joint joint="index_mcp_flexion" coef="-0.012"/><joint joint="index_pip_flexion" coef="-0.0065"/><joint joint="index_dip_flexion" coef="-0.00364"/></fixed>
    <!-- index_FDS: §2.1 [D] 0.5, 1.1, 0.9 × FDP; adduction moment arm 1.45 reversed to radial +; §2.2 [D] F0 nominal 127.75 -->
    <fixed name="index_FDS"><joint joint="index_mcp_abduction" coef="0.00145"/><joint joint="index_mcp_flexion" coef="-0.0132"/><joint joint="index_pip_flexion" coef="-0.00585"/></fixed>
    <!-- index_EIP: §2.1 [V] MCP; PIP/DIP through the slips [E]; adduction moment arm 0.3 reversed to radial +; §2.2 [D] F0 nominal 39.2 -->
    <fixed name="index_EIP"><joint joint="index_mcp_abduction" coef="0.0003"/><joint joint="index_mcp_flexion" coef="0.00777"/><joint joint="index_pip_flexion" coef="0.001375"/><joint joint="index_dip_flexion" coef="0.00075"/></fixed>
    <!-- index_EDC: §2.1 [V] MCP; PIP/DIP through the slips [E]; adduction moment arm -1.19 reversed to radial +; §2.2 [D] F0 nominal 48.65 -->
    <fixed name="index_EDC"><joint joint="index_mcp_abduction" coef="-0.00119"/><joint joint="index_mcp_flexion" coef="0.00777"/><joint joint="index_pip_flexion" coef="0.001375"/><joint joint="index_dip_flexion" coef="0.00075"/></fixed>
    <!-- index_LUM: §2.1 [V] MCP; PIP/DIP through the slips [E]; adduction moment arm -3.84 reversed to radial +; §2.2 [D] F0 nominal 12.6 -->
    <fixed name="index_LUM"><joint joint="index_mcp_abduction" coef="-0.00384"/><joint joint="index_mcp_flexion" coef="-0.007"/><joint joint="index_pip_flexion" coef="0.001375"/><joint joint="index_dip_flexion" coef="0.00075"/></fixed>
    <!-- index_FDI: §2.1 [V] (DI); adduction moment arm -6.77 reversed to radial +; §2.2 [D] F0 nominal 145.6 -->
    <fixed name="index_FDI"><joint joint="index_mcp_abduction" coef="-0.00677"/><joint joint="index_mcp_flexion" coef="-0.002"/></fixed>
    <!-- index_PI: §2.1 [V] MCP; PIP/DIP through the slips [E]; adduction moment arm 4.08 reversed to radial +; §2.2 [D] F0 nominal 56.0 -->
    <fixed name="index_PI"><joint joint="index_mcp_abduction" coef="0.00408"/><joint joint="index_mcp_flexion" coef="-0.004"/><joint joint="index_pip_flexion" coef="0.001375"/><joint joint="index_dip_flexion" coef="0.00075"/></fixed>
    <!-- middle_FDP: MODEL-DERIVED: MyoHand FDP3, §5.3 posture B [M]; §5.1 [M] F0 212.4 -->
    <fixed name="middle_FDP"><joint joint="middle_mcp_abduction" coef="0.00015"/><joint joint="middle_mcp_flexion" coef="-0.01275"/><joint joint="middle_pip_flexion" coef="-0.01202"/><joint joint="middle_dip_flexion" coef="-0.00308"/></fixed>
    <!-- middle_FDS: MODEL-DERIVED: MyoHand FDS3, §5.3 posture B [M]; §5.1 [M] F0 258.8 -->
    <fixed name="middle_FDS"><joint joint="middle_mcp_abduction" coef="0.00094"/><joint joint="middle_mcp_flexion" coef="-0.01576"/><joint joint="middle_pip_flexion" coef="-0.00958"/></fixed>
    <!-- middle_EDC: MODEL-DERIVED: MyoHand EDC3, §5.3 posture B [M]; §5.1 [M] F0 94.4 -->
    <fixed name="middle_EDC"><joint joint="middle_mcp_abduction" coef="-0.00093"/><joint joint="middle_mcp_flexion" coef="0.00792"/><joint joint="middle_pip_flexion" coef="0.00382"/><joint joint="middle_dip_flexion" coef="0.0031"/></fixed>
    <!-- middle_LUM: MODEL-DERIVED: MyoHand LU_RB3, §5.3 posture B [M]; §5.1 [M] F0 98.0 -->
    <fixed name="middle_LUM"><joint joint="middle_mcp_abduction" coef="-0.0082"/><joint joint="middle_mcp_flexion" coef="-0.00521"/><joint joint="middle_pip_flexion" coef="0.0014"/></fixed>
    <!-- middle_DI2: MODEL-DERIVED: MyoHand RI3, §5.3 posture B [M]; §5.1 [M] F0 61.2 -->
    <fixed name="middle_DI2"><joint joint="middle_mcp_abduction" coef="-0.00557"/><joint joint="middle_mcp_flexion" coef="-0.00882"/></fixed>
    <!-- middle_DI3: MODEL-DERIVED: MyoHand UI_UB3, §5.3 posture B [M]; §5.1 [M] F0 98.0 -->
    <fixed name="middle_DI3"><joint joint="middle_mcp_abduction" coef="0.00428"/><joint joint="middle_mcp_flexion" coef="-0.00342"/><joint joint="middle_pip_flexion" coef="0.00043"/></fixed>
  </tendon>
  <actuator>
    <!-- Muscles pull only: tension 0 … F0 (MuJoCo muscle force −F0 … 0); lengthrange from the joint ranges -->
    <muscle name="thumb_FPB" tendon="thumb_FPB" force="23.4" lengthrange="-0.025164 0.020667"/>
    <muscle name="thumb_ADD" tendon="thumb_ADD" force="141.6" lengthrange="-0.041366 0.047369"/>
    <muscle name="thumb_APB" tendon="thumb_APB" force="24.1" lengthrange="-0.020376 0.017326"/>
    <muscle name="thumb_OPP" tendon="thumb_OPP" force="36.1" lengthrange="-0.013809 0.011424"/>
    <muscle name="thumb_FPL" tendon="thumb_FPL" force="73.6" lengthrange="-0.030371 0.021235"/>
    <muscle name="thumb_EPB" tendon="thumb_EPB" force="16.6" lengthrange="-0.017965 0.018860"/>
    <muscle name="thumb_EPL" tendon="thumb_EPL" force="34.7" lengthrange="-0.020304 0.028970"/>
    <muscle name="thumb_APL" tendon="thumb_APL" force="68.3" lengthrange="-0.013210 0.010835"/>
    <muscle name="index_FDP" tendon="index_FDP" force="143.5" lengthrange="-0.035537 0.000759"/>
    <muscle name="index_FDS" tendon="index_FDS" force="127.75" lengthrange="-0.030303 0.000380"/>
    <muscle name="index_EIP" tendon="index_EIP" force="39.2" lengthrange="-0.000079 0.015622"/>
    <muscle name="index_EDC" tendon="index_EDC" force="48.65" lengthrange="-0.000312 0.015855"/>
    <muscle name="index_LUM" tendon="index_LUM" force="12.6" lengthrange="-0.012001 0.004343"/>
    <muscle name="index_FDI" tendon="index_FDI" force="145.6" lengthrange="-0.004914 0.001772"/>
    <muscle name="index_PI" tendon="index_PI" force="56.0" lengthrange="-0.007351 0.004406"/>
    <muscle name="middle_FDP" tendon="middle_FDP" force="212.4" lengthrange="-0.043786 0.000039"/>
    <muscle name="middle_FDS" tendon="middle_FDS" force="258.8" lengthrange="-0.040050 0.000246"/>
    <muscle name="middle_EDC" tendon="middle_EDC" force="94.4" lengthrange="-0.000243 0.023554"/>
    <muscle name="middle_LUM" tendon="middle_LUM" force="98.0" lengthrange="-0.010331 0.004346"/>
    <muscle name="middle_DI2" tendon="middle_DI2" force="61.2" lengthrange="-0.015313 0.001458"/>
    <muscle name="middle_DI3" tendon="middle_DI3" force="98.0" lengthrange="-0.006493 0.001796"/>
  </actuator>
  <!-- The primitive geoms overlap where the links meet (the palm box reaches past the knuckles; MuJoCo's parent filter does not apply to a palm fixed to the world): these pairs touch at every pose, so they are excluded from collisions. -->
  <contact>
    <exclude body1="palm" body2="index_proximal"/>
    <exclude body1="palm" body2="middle_proximal"/>
    <exclude body1="palm" body2="ring_proximal"/>
    <exclude body1="palm" body2="little_proximal"/>
    <exclude body1="palm" body2="thumb_metacarpal"/>
    <exclude body1="palm" body2="thumb_proximal"/>
  </contact>
</mujoco>
