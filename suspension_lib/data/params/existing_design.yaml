name: existing_design
title: The thesis's stated existing design (Tables 6.1 and 7.4, §4.3)
description: >
  The "existing design" values as the thesis prints them in SI (Table 6.1: k, V0, F_seal,
  T_p + T_or, T_hyd; Table 7.4: P0; §4.3: the 28.8 kg mass). Several of them cannot be
  derived from the listings (V0, T_p + T_or, T_hyd) or carry a unit slip (F_seal = 5.5 × 0.3048;
  P0 = 58.63 / 6.934e-4, the lbf·ft number over an SI volume). The remaining keys, which the
  tables do not give, come from the listings. The book does not reproduce with this set; it
  is here to show what the printed values would do.
used_by:
  ch2: Reconciliation table and static characteristics beside the listing sets.
listing:
  program: OPTT (for the keys the tables do not give)
  constants:
    PA: "2116.8"
    AC: "0.0122"
    K: "12.*11.8"
    M: "63.5/32.2"
parameters:
  mass_kg:
    value: 28.8
    unit: kg
    provenance: text
    source: §4.3 (measured from the static deflection); §2.3 gives 1/6 × (100 + 73) kg
  spring_rate_N_per_m:
    value: {table: "6.1", row: k, column: existing}
    unit: N/m
    provenance: table
    source: Table 6.1, existing design, 2.067e3 N/m
  seal_friction_N:
    value: {table: "6.1", row: Fseal, column: existing}
    unit: N
    provenance: table
    source: Table 6.1, existing design
    note: Equals 5.5 lbf × 0.3048 (a unit slip); the listings use 5.5 lbf = 24.47 N.
  guide_friction_N:
    value: 0.0
    unit: N
    provenance: assumed
    source: The fork alone.
  friction_band_m_per_s:
    value: 0.003243974
    unit: m/s
    provenance: assumed
    source: OPTT's rule 0.01·2π·√(k/m)/50 evaluated with the text mass (63.5/32.2 slug).
    us: {expression: "0.01*6.28*SQRT(K/M)/50.", unit: ft/s}
  laminar_damping_N_s_per_m:
    value: 0.0
    unit: N·s/m
    provenance: assumed
    source: The system model is turbulent only (§2.3).
  quadratic_damping_compression_kg_per_m:
    value: {table: "6.1", row: T, column: existing}
    unit: kg/m
    provenance: table
    source: Table 6.1, existing T_p + T_or
    note: The table gives one value; used in both directions (assumed symmetric).
  quadratic_damping_extension_kg_per_m:
    value: {table: "6.1", row: T, column: existing}
    unit: kg/m
    provenance: assumed
    source: Table 6.1 gives one T_p + T_or; assumed the same in extension.
  hydraulic_stop_damping_kg_per_m:
    value: {table: "6.1", row: Thyd, column: existing}
    unit: kg/m
    provenance: table
    source: Table 6.1, existing T_hyd
  hydraulic_stop_travel_m:
    value: 0.21336
    unit: m
    provenance: listing
    source: "OPTT, DIFFUN: IF(Y(1).LT..70)BBCONE=0."
    us: {expression: ".70", unit: ft}
  air_gas_constant_J:
    value: 58.62697
    unit: J
    provenance: derived
    source: MRT = P0·V0 = 84.55 kPa × 6.934e-4 m³ (Tables 7.4 and 6.1)
    note: Numerically the listing's 58.63 in lbf·ft, unconverted; the listing value is 79.49 J.
  air_volume_m3:
    value: {table: "6.1", row: V0, column: existing}
    unit: m³
    provenance: table
    source: Table 6.1, existing V0
  air_area_m2:
    value: 0.001133417
    unit: m²
    provenance: listing
    source: "OPTT: AC=0.0122"
    us: {expression: AC, unit: ft^2}
  atmospheric_pressure_Pa:
    value: 101352.9
    unit: Pa
    provenance: listing
    source: "OPTT: PA=2116.8"
    us: {expression: PA, unit: lbf/ft^2}
  max_travel_m:
    value: 0.332232
    unit: m
    provenance: listing
    source: "OPTT, CONST: PHI(5)=1.09-XMMAX"
    us: {expression: "1.09", unit: ft}
alternatives:
  air_gas_constant_J:
    - label: listing
      value: 79.49161
      provenance: listing
      source: "OPTT: MRTA=58.63 lbf·ft, converted"
      us: {expression: "58.63", unit: lbf*ft}
