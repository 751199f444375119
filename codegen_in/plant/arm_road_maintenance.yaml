# Default manipulator: a 4-joint, 1.9 t road-maintenance arm (slew, boom, arm, tool) with 7.5 m reach.
# physics.md 3.3 proposes it [A]; cylinder sizing after physics.md 2.9 and 3.3 [D]; friction after 2.8.
# Frames: the slew joint turns about chassis z at the slew bearing (vehicle parameters slew_bearing_*);
# joint angle 0 points the arm forward (+x), positive slew turns it to the left; boom, arm and tool
# are pitch joints, angle 0 = in line with the previous segment (boom: horizontal), positive = up.
model: plant
description: 4-joint hydraulic road-maintenance arm
parameters:
  # --- slew column ------------------------------------------------------------------------------
  slew_mass_kg:
    value: 400.0
    unit: kg
    range: "> 0"
    description: slew column (turret) mass
    source: "[A] physics.md 3.3 proposed arm"
  slew_com_height_m:
    value: 0.5
    unit: m
    range: "(-inf, inf)"
    description: slew column centre of mass above the slew bearing
    source: "[A]"
  slew_izz_kgm2:
    value: 60.0
    unit: kg m^2
    range: "> 0"
    description: slew column inertia about its vertical axis
    source: "[A] about 0.5 m r^2 for r = 0.55 m"
  slew_ixx_kgm2:
    value: 50.0
    unit: kg m^2
    range: "> 0"
    description: slew column inertia about its horizontal axes (at its centre of mass)
    source: "[A]"
  boom_pivot_radius_m:
    value: 1.0
    unit: m
    range: ">= 0"
    description: horizontal distance of the boom pivot from the slew axis
    source: "[A] physics.md 3.3 (pivot about 1 m off-centre)"
  boom_pivot_height_m:
    value: 1.0
    unit: m
    range: "(-inf, inf)"
    description: height of the boom pivot above the slew bearing
    source: "[A]"

  # --- segments ----------------------------------------------------------------------------------
  boom_length_m:
    value: 3.5
    unit: m
    range: "> 0"
    description: boom, pivot to elbow
    source: "[A] physics.md 3.3"
  boom_mass_kg:
    value: 600.0
    unit: kg
    range: "> 0"
    description: boom mass (cylinder included)
    source: "[A] physics.md 3.3"
  boom_com_m:
    value: 1.6
    unit: m
    range: "(-inf, inf)"
    description: boom centre of mass from its pivot, along the boom
    source: "[D] physics.md 3.3 cylinder sizing (600 kg at 1.6 m)"
  boom_inertia_kgm2:
    value: 612.0
    unit: kg m^2
    range: "> 0"
    description: boom inertia about its centre of mass, transverse
    source: "[D] slender rod m L^2 / 12"
  arm_length_m:
    value: 3.0
    unit: m
    range: "> 0"
    description: arm (stick), elbow to tool joint
    source: "[A] physics.md 3.3"
  arm_mass_kg:
    value: 350.0
    unit: kg
    range: "> 0"
    description: arm mass (cylinder included)
    source: "[A] physics.md 3.3"
  arm_com_m:
    value: 1.5
    unit: m
    range: "(-inf, inf)"
    description: arm centre of mass from the elbow
    source: "[A] mid-length"
  arm_inertia_kgm2:
    value: 262.5
    unit: kg m^2
    range: "> 0"
    description: arm inertia about its centre of mass, transverse
    source: "[D] slender rod m L^2 / 12"
  tool_length_m:
    value: 1.0
    unit: m
    range: "> 0"
    description: tool link, tool joint to tool tip (the end effector)
    source: "[A] physics.md 3.3"
  tool_mass_kg:
    value: 500.0
    unit: kg
    range: "> 0"
    description: tool link with the mower head
    source: "[A] physics.md 3.3"
  tool_com_m:
    value: 0.7
    unit: m
    range: "(-inf, inf)"
    description: tool centre of mass from the tool joint
    source: "[A] head-heavy"
  tool_inertia_kgm2:
    value: 60.0
    unit: kg m^2
    range: "> 0"
    description: tool inertia about its centre of mass, all axes
    source: "[A]"
  segment_axial_inertia_kgm2:
    value: 5.0
    unit: kg m^2
    range: "> 0"
    description: inertia of boom, arm and tool about their own long axes
    source: "[A] small"

  # --- joint limits (the cylinders' strokes follow from them) --------------------------------------
  slew_min_rad:
    value: -2.8
    unit: rad
    range: "[-6.2832, 6.2832]"
    description: slew end stop, to the right
    source: "[A] hose-limited slew ring"
  slew_max_rad:
    value: 2.8
    unit: rad
    range: "[-6.2832, 6.2832]"
    description: slew end stop, to the left
    source: "[A]"
  boom_min_rad:
    value: -0.6
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: boom lowest elevation (cylinder retracted)
    source: "[A]"
  boom_max_rad:
    value: 1.2
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: boom highest elevation (cylinder extended)
    source: "[A]"
  arm_min_rad:
    value: -2.2
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: arm folded down relative to the boom (cylinder retracted)
    source: "[A]"
  arm_max_rad:
    value: 0.25
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: arm over-stretched relative to the boom (cylinder extended)
    source: "[A]"
  tool_min_rad:
    value: -1.2
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: tool down relative to the arm (cylinder retracted)
    source: "[A]"
  tool_max_rad:
    value: 1.2
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: tool up relative to the arm (cylinder extended)
    source: "[A]"

  # --- cylinder linkages (physics.md 2.9: L = sqrt(a^2 + c^2 - 2 a c cos(phi + gamma0))) -------------
  boom_cyl_a_m:
    value: 0.45
    unit: m
    range: "> 0"
    description: boom cylinder, joint axis to the base pin
    source: "[A] lever arm 0.26-0.45 m over the range (physics.md 2.9, 3.3: r about 0.35 m)"
  boom_cyl_c_m:
    value: 1.6
    unit: m
    range: "> 0"
    description: boom cylinder, joint axis to the rod pin
    source: "[A]"
  boom_cyl_gamma0_rad:
    value: 1.15
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: boom cylinder, linkage angle at joint angle 0
    source: "[A]"
  arm_cyl_a_m:
    value: 0.4
    unit: m
    range: "> 0"
    description: arm cylinder, joint axis to the base pin
    source: "[A] lever arm 0.18 m stretched, 0.33 m folded"
  arm_cyl_c_m:
    value: 1.3
    unit: m
    range: "> 0"
    description: arm cylinder, joint axis to the rod pin
    source: "[A]"
  arm_cyl_gamma0_rad:
    value: 2.55
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: arm cylinder, linkage angle at joint angle 0
    source: "[A]"
  tool_cyl_a_m:
    value: 0.2
    unit: m
    range: "> 0"
    description: tool cylinder, joint axis to the base pin
    source: "[A] lever arm 0.05-0.19 m"
  tool_cyl_c_m:
    value: 0.7
    unit: m
    range: "> 0"
    description: tool cylinder, joint axis to the rod pin
    source: "[A]"
  tool_cyl_gamma0_rad:
    value: 1.6
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: tool cylinder, linkage angle at joint angle 0
    source: "[A]"
  boom_bore_m:
    value: 0.125
    unit: m
    range: "> 0"
    description: boom cylinder bore
    source: "[D] physics.md 3.3 sizing: 110-125 mm for 61 kN m at 200 bar"
  boom_rod_m:
    value: 0.07
    unit: m
    range: ">= 0"  # 0 = equal areas; below boom_bore_m
    description: boom cylinder rod diameter
    source: "[A]"
  arm_bore_m:
    value: 0.125
    unit: m
    range: "> 0"
    description: arm cylinder bore
    source: "[A] holds the stretched arm (23 kN m at r = 0.18 m) below 120 bar"
  arm_rod_m:
    value: 0.07
    unit: m
    range: ">= 0"  # 0 = equal areas; below arm_bore_m
    description: arm cylinder rod diameter
    source: "[A]"
  tool_bore_m:
    value: 0.08
    unit: m
    range: "> 0"
    description: tool cylinder bore
    source: "[A]"
  tool_rod_m:
    value: 0.045
    unit: m
    range: ">= 0"  # 0 = equal areas; below tool_bore_m
    description: tool cylinder rod diameter
    source: "[A]"

  # --- slew drive ------------------------------------------------------------------------------------
  slew_motor_displacement_m3prad:
    value: 7.96e-6
    unit: m^3/rad
    range: "> 0"
    description: slew motor displacement (50 cm^3/rev)
    source: "[A] physics.md 2.6"
  slew_gear_ratio:
    value: 100.0
    unit: "1"
    range: "> 0"
    description: slew gear ratio, motor to slew ring
    source: "[A] physics.md 2.6"
  slew_motor_efficiency:
    value: 0.9
    unit: "1"
    range: "(0, 1]"
    description: hydro-mechanical efficiency of the slew drive
    source: "[A]"

  # --- end stops ---------------------------------------------------------------------------------
  cylinder_stop_stiffness_npm:
    value: 1.0e7
    unit: N/m
    range: "> 0"  # without stops a piston leaves its stroke and a chamber volume turns negative
    description: cylinder end stop stiffness beyond the stroke
    source: "[S] Chrono hydraulic actuator end damper (physics.md 2.7)"
  cylinder_stop_damping_nspm:
    value: 5.0e4
    unit: N s/m
    range: ">= 0"
    description: cylinder end stop damping (fades in over the first millimetre)
    source: "[A] Chrono uses 5e3 N s/m [S] on a lighter load"
  slew_stop_stiffness_Nmprad:
    value: 1.0e7
    unit: N m/rad
    range: ">= 0"  # 0 = a slew without end stops
    description: slew end stop stiffness
    source: "[A]"
  slew_stop_damping_Nmsprad:
    value: 2.0e5
    unit: N m s/rad
    range: ">= 0"
    description: slew end stop damping (fades in over the first milliradian)
    source: "[A]"

  # --- friction: viscous + LuGre (Stribeck) in each cylinder and the slew drive (physics.md 2.8) ------
  cyl_coulomb_N:
    value: 1500.0
    unit: N
    range: "> 0"  # LuGre divides by F_c + (F_s - F_c) exp(-(v/v_s)^2), which tends to F_c
    description: Coulomb friction F_c of a cylinder
    source: "[A] physics.md 2.8: 0.5-2 % of the maximum force"
  cyl_stiction_N:
    value: 2200.0
    unit: N
    range: "> 0"  # as cyl_coulomb_N
    description: static friction F_s of a cylinder
    source: "[A] physics.md 2.8: 1.3-1.6 F_c"
  cyl_stribeck_speed_mps:
    value: 0.01
    unit: m/s
    range: "> 0"
    description: Stribeck velocity v_s of a cylinder
    source: "[A] physics.md 2.8: 5-20 mm/s"
  cyl_viscous_nspm:
    value: 5000.0
    unit: N s/m
    range: ">= 0"
    description: viscous friction sigma_2 of a cylinder
    source: "[A] physics.md 2.8: 2e3-2e4 N s/m"
  cyl_bristle_stiffness_npm:
    value: 2.0e6
    unit: N/m
    range: ">= 0"  # 0 leaves viscous friction and bristle damping only
    description: LuGre bristle stiffness sigma_0 of a cylinder
    source: "[A] below physics.md 2.8's 1e7-1e8 N/m: the bristle pole -sigma_0 |v| / g must stay inside RK4's region at 2 kHz up to |v| of about 1 m/s (pre-sliding F_c / sigma_0 = 0.75 mm)"
  cyl_bristle_damping_nspm:
    value: 1.0e5
    unit: N s/m
    range: ">= 0"
    description: LuGre bristle damping sigma_1 of a cylinder
    source: "[A] well below the micro-damping rule's 2 sqrt(sigma_0 m) on these heavy loads"
  slew_coulomb_Nm:
    value: 400.0
    unit: N m
    range: "> 0"  # as cyl_coulomb_N
    description: Coulomb friction of the slew drive
    source: "[A]"
  slew_stiction_Nm:
    value: 600.0
    unit: N m
    range: "> 0"  # as cyl_coulomb_N
    description: static friction of the slew drive
    source: "[A]"
  slew_stribeck_speed_radps:
    value: 0.01
    unit: rad/s
    range: "> 0"
    description: Stribeck velocity of the slew drive
    source: "[A]"
  slew_viscous_Nmsprad:
    value: 2000.0
    unit: N m s/rad
    range: ">= 0"
    description: viscous friction of the slew drive
    source: "[A]"
  slew_bristle_stiffness_Nmprad:
    value: 2.0e5
    unit: N m/rad
    range: ">= 0"  # 0 leaves viscous friction and bristle damping only
    description: LuGre bristle stiffness of the slew drive
    source: "[A] bristle pole -sigma_0 |w| / g inside RK4's region at 2 kHz up to |w| of about 2 rad/s"
  slew_bristle_damping_Nmsprad:
    value: 2.0e4
    unit: N m s/rad
    range: ">= 0"
    description: LuGre bristle damping of the slew drive
    source: "[A]"

  # --- initial pose (scenarios may start elsewhere; the pressures below hold this pose) ------------
  initial_slew_rad:
    value: -1.5708
    unit: rad
    range: "[-6.2832, 6.2832]"
    description: initial slew angle (-pi/2 = arm to the right, over the verge)
    source: "[A] working pose of a verge mower"
  initial_boom_rad:
    value: 0.5
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: initial boom elevation
    source: "[A]"
  initial_arm_rad:
    value: -1.5
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: initial arm angle relative to the boom
    source: "[A]"
  initial_tool_rad:
    value: -0.4
    unit: rad
    range: "[-3.1416, 3.1416]"
    description: initial tool angle relative to the arm
    source: "[A]"
  initial_rod_pressure_Pa:
    value: 2.0e6
    unit: Pa
    range: ">= 0"
    description: initial rod-side (and slew) chamber pressure; the piston side then holds the static load
    source: "[A] 20 bar back pressure"
