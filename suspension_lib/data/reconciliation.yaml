# Where the thesis text/tables and its own program listings disagree (chapter 2).
# Numbers are not typed here: each row names the thesis value (a table cell or a parameter
# of the existing_design set) and the listing values (a parameter key of a bundled set, or an
# expression over a set's listing constants with its US unit); suspension_lib.reconciliation
# computes the values and the ratio. Only the verdict and the explanation are words.
rows:
  - id: k
    quantity: Spring rate k
    unit: N/m
    thesis: {table: "6.1", parameter: k, column: existing}
    listings:
      - {set: optf, key: spring_rate_N_per_m}
      - {set: optt, key: spring_rate_N_per_m}
      - {set: stochastic, key: spring_rate_N_per_m}
    verdict: match
    explanation: 141.6 lbf/ft converts to 2066.5 N/m.
  - id: mass
    quantity: Mass m
    unit: kg
    thesis: {set: existing_design, key: mass_kg}
    listings:
      - {set: optf, key: mass_kg}
      - {set: optt, key: mass_kg}
      - {set: stochastic, key: mass_kg}
    hypothesis:
      description: the text mass coded as the listings would, 63.5/32.2 slug (OPTT's 73.5 read as 63.5)
      value: {set: optt, expression: "63.5/32.2", us_unit: slug}
    verdict: unexplained
    explanation: >
      The text's 28.8 kg (measured; 1/6 × (100 + 73) kg) would be coded 63.5/32.2 slug. OPTF's
      93.5 lb is corroborated by App. III's 2.90 slug; OPTT's printed 73.5 may be an OCR
      reading of 63.5, and the time-domain claims fit 28.8 kg.
  - id: Fseal
    quantity: Seal friction F_seal
    unit: N
    thesis: {table: "6.1", parameter: Fseal, column: existing}
    listings:
      - {set: optf, key: seal_friction_N}
      - {set: optt, key: seal_friction_N}
      - {set: stochastic, key: seal_friction_N}
    hypothesis:
      description: 5.5 lbf times the ft→m factor (a unit slip)
      value: {set: optt, expression: "FCOUL*0.3048", us_unit: none}
    verdict: unit slip
    explanation: 1.677 ≈ 5.5 × 0.3048 = 1.676 — the lbf number multiplied by the ft→m factor (the newtons divided by the slug→kg factor).
  - id: V0
    quantity: Air volume V0
    unit: m³
    thesis: {table: "6.1", parameter: V0, column: existing}
    listings:
      - {set: optf, key: air_volume_m3}
      - {set: optt, key: air_volume_m3}
      - {set: stochastic, key: air_volume_m3}
    verdict: unexplained
    explanation: 0.01525 ft³ = 4.318e-4 m³; no unit slip tried reproduces 6.934e-4 m³.
  - id: P0
    quantity: Initial air pressure P0
    unit: Pa
    thesis: {table: "7.4", parameter: P0, column: existing, scale: 1000.0}
    listings:
      - {set: optf, expression: MRTA/VO, us_unit: "lbf/ft^2"}
      - {set: optt, expression: MRTA/VO, us_unit: "lbf/ft^2"}
      - {set: stochastic, expression: MRT/VO, us_unit: "lbf/ft^2"}
    hypothesis:
      description: the listing's 58.63 (lbf·ft, unconverted) divided by Table 6.1's V0 in m³
      value: {set: optt, expression: MRTA, us_unit: none}
      divide_by: {table: "6.1", parameter: V0, column: existing}
    verdict: unit slip
    explanation: >
      84.55 kPa = 58.63 / 6.934e-4: the lbf·ft number divided by the SI volume. As an absolute
      pressure it would lie below atmospheric. The listing's P0 = MRT/V0 is 184.1 kPa absolute
      (82.7 kPa gauge) with 58.63, 121.3 kPa with OPTF's 38.63.
  - id: T_compression
    quantity: Quadratic damping T_p + T_or (compression)
    unit: kg/m
    thesis: {table: "6.1", parameter: T, column: existing}
    listings:
      - {set: optf, key: quadratic_damping_compression_kg_per_m}
      - {set: optt, key: quadratic_damping_compression_kg_per_m}
      - {set: stochastic, key: quadratic_damping_compression_kg_per_m}
    verdict: unexplained
    explanation: >
      No combination of the listing's piston, orifice and stop coefficients, densities or unit
      factors gives Table 6.1's value. Nearest: T_or alone with RO = 1.709 (43.35 kg/m) and
      App. III's T (35.94 kg/m).
  - id: T_extension
    quantity: Quadratic damping T_p + T_or (extension)
    unit: kg/m
    thesis: {table: "6.1", parameter: T, column: existing}
    listings:
      - {set: optf, key: quadratic_damping_extension_kg_per_m}
      - {set: optt, key: quadratic_damping_extension_kg_per_m}
      - {set: stochastic, key: quadratic_damping_extension_kg_per_m}
    verdict: unexplained
    explanation: The thesis gives one T_p + T_or; the listings' extension coefficient is 4.3× the compression one.
  - id: Thyd
    quantity: Hydraulic-stop coefficient T_hyd
    unit: kg/m
    thesis: {table: "6.1", parameter: Thyd, column: existing}
    listings:
      - {set: optf, key: hydraulic_stop_damping_kg_per_m}
      - {set: optt, key: hydraulic_stop_damping_kg_per_m}
    verdict: unexplained
    explanation: Even the ratio T_hyd/(T_p + T_or) disagrees (thesis 0.75, listing BCONE/BOR = 1.81), so no single factor fixes both.
  - id: MRT
    quantity: Gas constant MRT
    unit: J
    thesis: {set: existing_design, key: air_gas_constant_J}
    listings:
      - {set: optf, key: air_gas_constant_J}
      - {set: optt, key: air_gas_constant_J}
      - {set: stochastic, key: air_gas_constant_J}
    verdict: unresolved
    explanation: >
      OPTF prints MRTA = 38.63, OPTT and App. III 58.63. With 58.63, OPTF's fixed FREQ(1)
      lies above the resonance (TR ≈ 0.85 < 1 for a "peak"); with 38.63 it lies near it. The
      thesis value here is P0·V0 from Tables 7.4 and 6.1, numerically 58.63 unconverted.
  - id: density
    quantity: Oil density ρ
    unit: kg/m³
    listings:
      - {set: optf, expression: RO, us_unit: "slug/ft^3"}
      - {set: optt, expression: RO, us_unit: "slug/ft^3"}
    verdict: unexplained
    explanation: OPTF multiplies 1.709 slug/ft³ by 1.2; OPTT does not. The thesis states no density.
  - id: DRING
    quantity: Piston-ring diameter DRING
    unit: m
    listings:
      - {set: optf, expression: DRING, us_unit: ft}
      - {set: optt, expression: DRING, us_unit: ft}
    verdict: small difference
    explanation: 1.085 in (OPTF) against 1.083 in (OPTT); T_p in compression 7.10 against 5.72 kg/m with the densities.
  - id: friction_band
    quantity: Friction band ε
    unit: m/s
    listings:
      - {set: optf, key: friction_band_m_per_s}
      - {set: optt, key: friction_band_m_per_s}
    verdict: unexplained
    explanation: OPTT has a factor 0.01 that OPTF lacks; OPTF's band (0.27 m/s) is wide enough to smear the friction over most of a stroke.
  - id: air_area
    quantity: Air-spring area
    unit: m²
    thesis: {expression: "(APIST + ATUBE)", set: optf, us_unit: "ft^2"}
    listings:
      - {set: optf, key: air_area_m2}
    verdict: model ≠ code
    explanation: Eq. 2.46 uses A_p + A_tube (the "thesis" column here); the code's AC = 0.0122 ft² is the full 1.496 in circle, A_p + A_tube + the rod.
