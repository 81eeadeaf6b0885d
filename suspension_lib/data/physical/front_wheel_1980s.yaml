name: front_wheel_1980s
title: Unsprung mass and tyre of a 1980s motocross front wheel, per fork leg
description: >
  The two-mass variant (physical-2dof) puts the fork leg between the sprung mass m and an
  unsprung mass m_u that rides on the tyre (vertical stiffness k_t, damping c_t) on the road.
  The thesis gives no unsprung mass and no tyre. Values per fork leg: half of the whole
  wheel's, as the sprung mass is per leg. Provenance "assumed": typical values for a
  21-inch spoked wheel with a 3.00-21 / 80/100-21 knobby tyre at off-road pressure
  (about 1 bar), not a measurement of the thesis's motorcycle; the ranges in the notes are
  what the values should be checked against when a measurement is available.
parameters:
  unsprung_mass_kg:
    value: 6.5
    unit: kg
    provenance: assumed
    source: >
      Half of 13 kg: a 21-inch spoked wheel with tyre and tube (≈ 8 kg), the drum-brake hub
      and brake plate (≈ 2 kg) and the two fork sliders with axle (≈ 3 kg) of a 1980s
      motocross motorcycle (order of magnitude as in Foale, Motorcycle Handling and Chassis
      Design, 2002, ch. 8 "unsprung mass").
    note: Plausible range 5-8 kg per leg.
  tyre_stiffness_N_per_m:
    value: 40000.0
    unit: N/m
    provenance: assumed
    source: >
      Half of 80 kN/m for the whole tyre: knobby front tyres at off-road pressures are much
      softer than road tyres (road motorcycle tyres ≈ 120-200 kN/m radially, Cossalter,
      Motorcycle Dynamics, 2006, ch. 2 "tyre radial stiffness"); 80 kN/m is a tyre deflection
      of ≈ 12 mm under a 100 kg front-wheel load.
    note: Plausible range 25-60 kN/m per leg.
  tyre_damping_N_s_per_m:
    value: 50.0
    unit: N·s/m
    provenance: assumed
    source: >
      Half of 100 N·s/m for the whole tyre: tyre damping ratios are a few per cent
      (Cossalter 2006, ch. 2); with m_u = 6.5 kg and k_t = 40 kN/m, c_t = 50 N·s/m is a ratio
      c_t / (2 (k_t m_u)^(1/2)) ≈ 0.05 of the wheel on the tyre alone.
    note: >
      The tyre is a unilateral contact: its force max(0, k_t u + c_t u̇), u the compression
      from the unloaded tyre (static value (m + m_u) g / k_t), pushes the wheel but never
      pulls it, so the wheel leaves the ground where that force would become negative
      (lift-off and touch-down located as events; results report the time off the ground).
