name: optt
title: Time-domain listing set (Appendix II, PROGRAM OPTT)
description: >
  The parameters of PROGRAM OPTT (time-domain optimization), as the listing prints them.
  OPTT differs from OPTF in the mass (73.5 lb, 33.3 kg, as printed), the gas constant
  (58.63 lbf·ft), the oil density (no ×1.2), the ring diameter (1.083 in) and the friction
  band (×0.01). The printed "73.5" is probably an OCR reading of 63.5 lb (28.8 kg, the
  text's mass): the time-domain claims of chapters 5 and 6 fit 28.8 kg (alternative "text").
used_by:
  ch5: >
    Time-domain index (Fig. 5.2) with the mass alternative "text" (28.8 kg = 63.5/32.2 slug):
    only with it does the hydraulic stop engage near 2.8 m/s, as §5.4 states.
  ch6: Time-domain optimization (Table 6.1) starts from this set with the same mass.
listing:
  program: OPTT
  constants:
    M: "73.5/(32.2)"         # slug, as printed
    K: "12.*11.8"            # printed 12.#11.8
    PA: "2116.8"
    AC: "0.0122"
    VO: "0.01525"            # printed VD=0.01525
    MRTA: "58.63"
    DIRING: ".853/12."
    DISLID: "1.175/12."
    DDAMP: ".825/12."
    DRING: "1.083/12."
    RO: "1.709"
    ATUBE: ".7854*((1.496/12.)**2.-(1.260/12.)**2.)"
    ACONE: ".7854*((1.0045/12.)**2.-(.9835/12.)**2.)"
    AOR: ".7854*(.237/12.)**2."   # printed ADR=...***2.
    APIST: "((1.260/12.)**2.-(.825/12.)**2.)*.7854"
    CD: ".67"
    DELTAV: "0.01*6.28*SQRT(K/M)/50."
    FCOUL: "5.5"
    B: "(APIST**3.)*RO/(2.*CD**2.)"
    BOR: "(ATUBE**3.)*RO/(2.*(CD*AOR)**2.)"
    BCONE: "BOR*(AOR/ACONE)**2."
    AS: ".7854*(DISLID**2.-DRING**2.)"
    AR: ".7854*(DIRING**2.-DDAMP**2.)"
parameters:
  mass_kg:
    value: 33.31217
    unit: kg
    provenance: listing
    source: "OPTT, IPER: M=73.5/(32.2)"
    us: {expression: M, unit: slug}
    note: Probably an OCR reading of 63.5 (28.8 kg, the text's mass); see the alternatives.
  spring_rate_N_per_m:
    value: 2066.497
    unit: N/m
    provenance: listing
    source: "OPTT, IPER: K=12.#11.8"
    us: {expression: K, unit: lbf/ft}
  seal_friction_N:
    value: 24.46522
    unit: N
    provenance: listing
    source: "OPTT, IPER: FCOUL=5.5"
    us: {expression: FCOUL, unit: lbf}
    note: Table 6.1's existing F_seal is 5.5 × 0.3048 N, a unit slip; see the alternatives.
  guide_friction_N:
    value: 0.0
    unit: N
    provenance: assumed
    source: OPTT models the fork alone; the test rig's guidance friction is not in the listing.
  friction_band_m_per_s:
    value: 0.00301523
    unit: m/s
    provenance: listing
    source: "OPTT, IPER: DELTAV=0.01*6.28*SQRT(K/M)/50."
    us: {expression: DELTAV, unit: ft/s}
    note: Computed with the listing mass; it does not follow a changed mass_kg.
  laminar_damping_N_s_per_m:
    value: 0.0
    unit: N·s/m
    provenance: assumed
    source: The system model is turbulent only (§2.3); the listing has no laminar term.
  quadratic_damping_compression_kg_per_m:
    value: 49.07004
    unit: kg/m
    provenance: listing
    source: "OPTT, DIFFUN: B/(M*(ASACT+AR)**2)+BOR/M with ASACT=AS unless ż < 0"
    us: {expression: "B/(AS+AR)**2+BOR", unit: slug/ft}
  quadratic_damping_extension_kg_per_m:
    value: 211.3631
    unit: kg/m
    provenance: listing
    source: "OPTT, DIFFUN: ASACT=0 while ż < 0"
    us: {expression: "B/AR**2+BOR", unit: slug/ft}
  hydraulic_stop_damping_kg_per_m:
    value: 78.47831
    unit: kg/m
    provenance: listing
    source: "OPTT: BCONE=BOR*(AOR/ACONE)**2"
    us: {expression: BCONE, unit: slug/ft}
  hydraulic_stop_travel_m:
    value: 0.21336
    unit: m
    provenance: listing
    source: "OPTT, DIFFUN: IF(Y(1).LT..70)BBCONE=0."
    us: {expression: ".70", unit: ft}
  air_gas_constant_J:
    value: 79.49161
    unit: J
    provenance: listing
    source: "OPTT, IPER: MRTA=58.63"
    us: {expression: MRTA, unit: lbf*ft}
  air_volume_m3:
    value: 0.0004318319
    unit: m³
    provenance: listing
    source: "OPTT, IPER: VD=0.01525 (VD is the OCR of VO)"
    us: {expression: VO, unit: ft^3}
  air_area_m2:
    value: 0.001133417
    unit: m²
    provenance: listing
    source: "OPTT, IPER: AC=0.0122"
    us: {expression: AC, unit: ft^2}
  atmospheric_pressure_Pa:
    value: 101352.9
    unit: Pa
    provenance: listing
    source: "OPTT, IPER: PA=2116.8"
    us: {expression: PA, unit: lbf/ft^2}
  max_travel_m:
    value: 0.332232
    unit: m
    provenance: listing
    source: "OPTT, CONST: PHI(5)=1.09-XMMAX; IPER: THERIT=50.*VFT/(1.09*AM)"
    us: {expression: "1.09", unit: ft}
alternatives:
  mass_kg:
    - label: text
      value: 28.77990
      provenance: listing
      source: "63.5/32.2 slug: the text's 28.8 kg (§4.3) coded as the listing would; '73.5' read as a mis-OCR of '63.5'"
      us: {expression: "63.5/32.2", unit: slug}
    - label: optf
      value: 42.37671
      provenance: listing
      source: "OPTF, IPERF: M=93.5/32.2"
      us: {expression: "93.5/32.2", unit: slug}
  seal_friction_N:
    - label: table
      value: {table: "6.1", row: Fseal, column: existing}
      provenance: table
      source: Table 6.1, existing design
  air_volume_m3:
    - label: table
      value: {table: "6.1", row: V0, column: existing}
      provenance: table
      source: Table 6.1, existing design
