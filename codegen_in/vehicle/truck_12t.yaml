# Default vehicle: a 12 t two-axle road-maintenance truck (without its arm).
# Values and their sources: ../shared/design/physics.md section 1 (1.3-1.8); tags as there:
# [S] read in a cited source, [D] derived, [A] assumption (a default to tune, not a fact), [K] standard.
# Frames: world W is the road frame (x forward along the road, y left, z up; road surface z = 0);
# chassis C has its origin at the sprung-mass centre of gravity, same axes when level.
model: vehicle
description: 12 t two-axle road-maintenance truck, chassis + two rigid axles + four wheels
parameters:
  # --- environment ---------------------------------------------------------------------------
  gravity_mps2:
    value: 9.81
    unit: m/s^2
    range: ">= 0"  # 0 allowed: weightless checks (energy tests)
    description: gravitational acceleration
    source: "[K] standard gravity, rounded"
  road_grade_rad:
    value: 0.0
    unit: rad
    range: "[-1.57, 1.57]"  # a slope, short of a vertical wall
    description: road inclination about the world y axis, positive uphill along +x (gravity gets a -x part)
    source: "[K] flat road; scenarios set slopes"
  road_bank_rad:
    value: 0.0
    unit: rad
    range: "[-1.57, 1.57]"  # a slope, short of a vertical wall
    description: road cross slope about the world x axis, positive when the right (-y) side is higher (gravity gets a +y part)
    source: "[K] flat road; scenarios set slopes"

  # --- chassis (sprung mass) -------------------------------------------------------------------
  chassis_mass_kg:
    value: 10000.0
    unit: kg
    range: "> 0"
    description: sprung mass of the chassis (cab, frame, body; without axles and arm)
    source: "[A] between the MAN 5t (7085 kg) and MAN 10t (10785 kg) chassis [S] of physics.md 1.8; total vehicle 11.8 t"
  chassis_ixx_kgm2:
    value: 4857.0
    unit: kg m^2
    range: "> 0"
    description: chassis roll inertia about its centre of gravity
    source: "[D] MAN 10t chassis Ixx 5238 kg m^2 [S] scaled by the mass ratio 10000/10785"
  chassis_iyy_kgm2:
    value: 40205.0
    unit: kg m^2
    range: "> 0"
    description: chassis pitch inertia about its centre of gravity
    source: "[D] MAN 10t chassis Iyy 43361 kg m^2 [S] scaled by the mass ratio 10000/10785"
  chassis_izz_kgm2:
    value: 41489.0
    unit: kg m^2
    range: "> 0"
    description: chassis yaw inertia about its centre of gravity
    source: "[D] MAN 10t chassis Izz 44746 kg m^2 [S] scaled by the mass ratio 10000/10785"
  wheelbase_m:
    value: 4.5
    unit: m
    range: "> 0"
    description: distance from the front to the rear axle
    source: "[S] MAN 5t wheelbase (physics.md 1.8)"
  cog_to_front_axle_m:
    value: 2.0
    unit: m
    range: "> 0"  # and below wheelbase_m (the rear axle's lever is their difference)
    description: longitudinal distance from the chassis centre of gravity back to the front axle
    source: "[A] Kraz tractor 2.0 m [S]; MAN 5t 1.748 m, MAN 10t 2.248 m [S]"
  cog_height_m:
    value: 1.3
    unit: m
    range: "> 0"
    description: height of the chassis centre of gravity above the road at the design position
    source: "[A] loaded truck chassis"
  roll_centre_height_front_m:
    value: 0.6
    unit: m
    range: ">= 0"
    description: height of the front axle's roll centre (its joint to the chassis) above the road
    source: "[A] rigid axle on leaf springs, near the spring seats"
  roll_centre_height_rear_m:
    value: 0.6
    unit: m
    range: ">= 0"
    description: height of the rear axle's roll centre (its joint to the chassis) above the road
    source: "[A] rigid axle on leaf springs, near the spring seats"

  # --- axles (unsprung masses, wheels included) -----------------------------------------------
  front_axle_mass_kg:
    value: 904.0
    unit: kg
    range: "> 0"
    description: front axle with knuckles and both wheels
    source: "[D] MAN 5t front axle tube 405 kg + knuckles 2 x 145.6 kg + tires 2 x 104 kg [S]"
  rear_axle_mass_kg:
    value: 917.0
    unit: kg
    range: "> 0"
    description: rear axle with both wheels
    source: "[D] MAN 5t rear axle tube 709 kg + tires 2 x 104 kg [S]"
  axle_ixx_kgm2:
    value: 552.0
    unit: kg m^2
    range: "> 0"
    description: roll inertia of an axle about its centre (wheels included)
    source: "[D] MAN 5t rear axle tube Ixx 329 kg m^2 [S] + 2 x 104 kg tires at 1.035 m"
  axle_iyy_kgm2:
    value: 16.5
    unit: kg m^2
    range: "> 0"
    description: pitch inertia of an axle about its centre, without the wheels' spin inertia
    source: "[S] MAN 5t rear axle tube Iyy"
  axle_izz_kgm2:
    value: 553.0
    unit: kg m^2
    range: "> 0"
    description: yaw inertia of an axle about its centre (wheels included)
    source: "[D] MAN 5t rear axle tube Izz 330 kg m^2 [S] + 2 x 104 kg tires at 1.035 m"
  track_front_m:
    value: 2.066
    unit: m
    range: "> 0"
    description: front wheel track (distance between the tire contact centres)
    source: "[S] MAN 5t spindle y = +-1.033 m (physics.md 1.8)"
  track_rear_m:
    value: 2.07
    unit: m
    range: "> 0"
    description: rear wheel track
    source: "[S] MAN 5t spindle y = +-1.035 m (physics.md 1.8)"

  # --- suspension --------------------------------------------------------------------------------
  spring_track_m:
    value: 1.0
    unit: m
    range: "> 0"
    description: lateral distance between the left and right spring of an axle
    source: "[D] physics.md 1.4 roll check (s = 1.0 m); MAN 5t 1.14-1.24 m [S]"
  spring_rate_front_npm:
    value: 300000.0
    unit: N/m
    range: "> 0"  # the static compression divides by it (with a zero quadratic term)
    description: linear rate of one front spring
    source: "[D] physics.md 1.4 roll check (k = 300 kN/m per spring)"
  spring_rate_rear_npm:
    value: 300000.0
    unit: N/m
    range: "> 0"  # the static compression divides by it (with a zero quadratic term)
    description: linear rate of one rear spring
    source: "[D] physics.md 1.4 roll check (k = 300 kN/m per spring)"
  spring_rate_quadratic_npm2:
    value: 600000.0
    unit: N/m^2
    range: ">= 0"
    description: progressive (quadratic) spring term k2 in F = k1 d + k2 d |d|, front and rear
    source: "[A] near the MAN 5t rear spring k2 = 621.6 kN/m^2 [S]"
  damper_compression_nspm:
    value: 52500.0
    unit: N s/m
    range: ">= 0"
    description: damper coefficient c in compression, F = c v / (1 + kappa |v|)
    source: "[S] MAN 5t damper, compression (physics.md 1.8)"
  damper_compression_degression_spm:
    value: 3.0
    unit: s/m
    range: ">= 0"
    description: damper degression kappa in compression
    source: "[S] MAN 5t damper, compression (physics.md 1.8)"
  damper_expansion_nspm:
    value: 98700.0
    unit: N s/m
    range: ">= 0"
    description: damper coefficient c in expansion (rebound)
    source: "[S] MAN 5t damper, expansion (physics.md 1.8)"
  damper_expansion_degression_spm:
    value: 4.78
    unit: s/m
    range: ">= 0"
    description: damper degression kappa in expansion
    source: "[S] MAN 5t damper, expansion (physics.md 1.8)"
  bump_stop_rate_npm2:
    value: 5000000.0
    unit: N/m^2
    range: ">= 0"
    description: quadratic rate of the bump and rebound stops beyond the travel limits
    source: "[D] fits Chrono's truck stop table (12.5 kN at 50 mm beyond the limit) [S] with F = k e^2"
  travel_compression_m:
    value: 0.08
    unit: m
    range: ">= 0"
    description: spring compression travel from the design position to the bump stop
    source: "[A] truck leaf suspension"
  travel_rebound_m:
    value: 0.1
    unit: m
    range: ">= 0"
    description: spring extension travel from the design position to the rebound stop
    source: "[A] truck leaf suspension"

  # --- tires and wheels ----------------------------------------------------------------------------
  tire_radius_m:
    value: 0.538
    unit: m
    range: "> 0"
    description: unloaded tire radius
    source: "[D] TMeasy truck guess for 315/80R22.5 (physics.md 1.8)"
  tire_rolling_radius_m:
    value: 0.52
    unit: m
    range: "> 0"
    description: dynamic rolling radius r_D (slip and wheel torque arm)
    source: "[D] r_D = 0.5 r_0 + 0.5 r_static with r_static = 0.503 m (physics.md 1.6, rho = 0.5)"
  tire_vertical_stiffness_npm:
    value: 800000.0
    unit: N/m
    range: "> 0"
    description: tire radial stiffness c_z
    source: "[A] between the TMeasy guess 487 kN/m [D] and measured 0.8-1.2 MN/m [A] (physics.md 1.8)"
  tire_vertical_damping_nspm:
    value: 2000.0
    unit: N s/m
    range: ">= 0"
    description: tire radial damping d_z
    source: "[A] radial damping ratio about 0.05 on the axle mass"
  tire_long_stiffness_npm:
    value: 720000.0
    unit: N/m
    range: "> 0"
    description: longitudinal stiffness c_x of the contact patch deflection (tire relaxation state)
    source: "[D] c_x = 0.9 c_z, Chrono TMeasy truck rule [S] (physics.md 1.6)"
  tire_lat_stiffness_npm:
    value: 640000.0
    unit: N/m
    range: "> 0"
    description: lateral stiffness c_y of the contact patch deflection
    source: "[D] c_y = 0.8 c_z, Chrono TMeasy truck rule [S] (physics.md 1.6)"
  tire_long_damping_nspm:
    value: 433.0
    unit: N s/m
    range: "> 0"  # with zero standstill damping the patch equation of a lifted wheel would divide by ~0
    description: longitudinal patch damping d_x at speed
    source: "[D] d = 0.05 sqrt(c_x m_tire) with m_tire = 104 kg, Chrono TMeasy rule [S] (physics.md 1.6)"
  tire_lat_damping_nspm:
    value: 408.0
    unit: N s/m
    range: "> 0"  # as tire_long_damping_nspm
    description: lateral patch damping d_y at speed
    source: "[D] d = 0.05 sqrt(c_y m_tire) with m_tire = 104 kg, Chrono TMeasy rule [S] (physics.md 1.6)"
  tire_standstill_damping_nspm:
    value: 100000.0
    unit: N s/m
    range: ">= 0"
    description: extra patch damping at standstill, fading with speed, so the vehicle on its tires does not ring
    source: "[A] damps the chassis-on-tire mode (about 15 rad/s), so a truck stopping under brakes rocks back once, not ringing"
  tire_standstill_speed_mps:
    value: 0.5
    unit: m/s
    range: "> 0"
    description: contact speed at which the standstill damping has fallen to half
    source: "[A]"
  tire_slip_stiffness_per_load:
    value: 17.7
    unit: "1"
    range: "> 0"
    description: longitudinal slip stiffness per unit wheel load, dF_x/ds / F_z (linear tire)
    source: "[S] Chrono TMeasy truck guess at the nominal load (physics.md 1.8)"
  tire_cornering_stiffness_per_load:
    value: 5.9
    unit: 1/rad
    range: "> 0"
    description: cornering stiffness per unit wheel load, dF_y/ds_y / F_z (linear tire)
    source: "[S] Chrono TMeasy truck guess at the nominal load (physics.md 1.8)"
  tire_friction_coefficient:
    value: 0.8
    unit: "1"
    range: "> 0"
    description: road friction coefficient; the linear tire force saturates smoothly at mu F_z
    source: "[S] TMeasy default peak friction (physics.md 1.8)"
  tire_rolling_resistance:
    value: 0.015
    unit: "1"
    range: "[0, 1)"  # a share of the wheel load
    description: rolling resistance coefficient (torque f F_z r_D against the spin)
    source: "[S] Chrono TMeasy (physics.md 1.8)"
  slip_speed_threshold_mps:
    value: 0.02
    unit: m/s
    range: "> 0"
    description: numerical threshold v_N in the slip denominator max(|v|, r_D |omega|, v_N) (paper, after Rill)
    source: "[A] physics.md 1.6 recommends 0.01-0.1 m/s with tire deflection states; it sets the creep on a slope, v_N F_x / C"
  wheel_spin_inertia_kgm2:
    value: 31.7
    unit: kg m^2
    range: "> 0"
    description: spin inertia of one wheel about its axle
    source: "[S] MAN 5t 14.00R20 tire Iyy (physics.md 1.8)"

  # --- brakes -----------------------------------------------------------------------------------
  brake_presliding_angle_rad:
    value: 0.01
    unit: rad
    range: "> 0"
    description: wheel rotation at which a held brake reaches its full torque (bristle stiffness = torque / this)
    source: "[A] holding stiffness of the brake at standstill (LuGre-type bristle state)"
  brake_damping_time_s:
    value: 0.05
    unit: s
    range: ">= 0"
    description: bristle damping time of the brake (damping = stiffness x this)
    source: "[A] damps the wheel-on-brake mode; its pole (torque/angle x this / wheel inertia) stays below 2400 1/s"
  brake_torque_max_Nm:
    value: 15000.0
    unit: N m
    range: ">= 0"
    description: brake torque capacity per wheel; larger commands are clamped
    source: "[A] about 0.5 g deceleration of the loaded truck"

  # --- steering ----------------------------------------------------------------------------------
  steering_ratio:
    value: 20.0
    unit: "1"
    range: "> 0"
    description: steering-wheel angle per mean road-wheel angle
    source: "[A] physics.md 1.7 (18-24)"
  steering_time_constant_s:
    value: 0.1
    unit: s
    range: "> 0"
    description: first-order lag of the power steering
    source: "[A] physics.md 1.7"
  max_road_wheel_angle_rad:
    value: 0.6807
    unit: rad
    range: "[0, 1.57]"  # short of 90 deg, where tan of the road-wheel angle diverges
    description: limit of the mean road-wheel angle (39 deg)
    source: "[S] Chrono MAN 5t (physics.md 1.7)"
  kingpin_track_m:
    value: 1.8
    unit: m
    range: ">= 0"  # 0 = parallel steering (no Ackermann)
    description: distance between the front steering axes (Ackermann geometry)
    source: "[A] slightly inside the 2.066 m front track"

  # --- manipulator mounting ----------------------------------------------------------------------
  slew_bearing_x_m:
    value: 0.5
    unit: m
    range: "(-inf, inf)"
    description: slew bearing centre ahead of the chassis centre of gravity (chassis x)
    source: "[A] arm mounted behind the cab"
  slew_bearing_y_m:
    value: 0.0
    unit: m
    range: "(-inf, inf)"
    description: slew bearing centre left of the chassis centre of gravity (chassis y)
    source: "[A] on the centre line"
  slew_bearing_z_m:
    value: 0.3
    unit: m
    range: "(-inf, inf)"
    description: slew bearing centre above the chassis centre of gravity (chassis z)
    source: "[A] on top of the frame"
