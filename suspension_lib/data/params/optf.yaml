name: optf
title: Frequency-domain listing set (Appendix II, PROGRAM OPTF)
description: >
  The parameters of PROGRAM OPTF (frequency-domain optimization), exactly as the listing
  prints them, converted to SI once by the loader's check against the listing expressions.
  The mass is the listing's 93.5 lb (42.4 kg), not the text's 28.8 kg, and the gas constant is
  the printed MRTA = 38.63 lbf·ft, not the 58.63 of OPTT and Appendix III (see the
  alternatives and the reconciliation in chapter 2).
used_by:
  ch4: >
    Frequency responses (Figs. 4.1, 4.2) and the frequency-domain index (Fig. 5.1). With the
    printed MRTA = 38.63 the fixed estimate FREQ(1) lies near the resonance, as a "peak"
    transmissibility should; with 58.63 it lies above it (TR < 1).
  ch6: Frequency-domain optimization (Tables 6.1-6.3) starts from this set.
listing:
  program: OPTF
  # Constants as the listing writes them (ft, slug, s, lbf), evaluated in order.
  constants:
    M: "93.5/32.2"           # slug: 93.5 lb weight / g
    K: "12.*11.8"            # lbf/ft: 11.8 lbf/in
    PA: "2116.8"             # lbf/ft²
    AC: ".0122"              # ft²
    VO: "0.01525"            # ft³
    MRTA: "38.63"            # lbf·ft, as printed (58.63 in OPTT and App. III)
    DIRING: ".853/12."
    DISLID: "1.175/12."      # printed "1:175/12."
    DDAMP: ".825/12"
    DRING: "1.085/12."       # OPTT prints 1.083/12.
    RO: "1.709*1.2"          # slug/ft³, ×1.2 only in OPTF
    ATUBE: ".7854*((1.496/12.)**2.-(1.260/12.)**2.)"
    ACONE: ".7854*((1.0045/12.)**2.-(.9835/12.)**2.)"
    AOR: ".7854*(.237/12.)**2."
    APIST: "((1.260/12.)**2.-(.825/12.)**2.)*.7854"
    CD: ".67"
    DELTAV: "6.28*SQRT(K/M)/50."
    FCOUL: "5.5"
    B: "(APIST**3.)*RO/(2.*CD**2.)"
    AS: ".7854*(DISLID**2.-DRING**2.)"   # printed ".7054": OCR, every other area uses .7854
    BOR: "(ATUBE**3.)*RO/(2.*(CD*AOR)**2.)"
    BCONE: "BOR*(AOR/ACONE)**2."
    AR: ".7854*(DIRING**2.-DDAMP**2.)"
parameters:
  mass_kg:
    value: 42.37671
    unit: kg
    provenance: listing
    source: "OPTF, IPERF: H=93.5/32.2 (H is the OCR of M)"
    us: {expression: M, unit: slug}
    note: The text states 28.8 kg (measured, §4.3); see the alternatives.
  spring_rate_N_per_m:
    value: 2066.497
    unit: N/m
    provenance: listing
    source: "OPTF, IPERF: K=12.*11.8 (printed 12.$11,8)"
    us: {expression: K, unit: lbf/ft}
    note: Agrees with Table 6.1 (2.067e3 N/m).
  seal_friction_N:
    value: 24.46522
    unit: N
    provenance: listing
    source: "OPTF, IPERF: FCOUL=5.5"
    us: {expression: FCOUL, unit: lbf}
    note: Table 6.1's existing F_seal is 5.5 × 0.3048 N, a unit slip (lbf treated as lbf/ft); see the alternatives.
  guide_friction_N:
    value: 0.0
    unit: N
    provenance: assumed
    source: OPTF models the fork alone; the test rig's guidance friction is not in the listing.
  friction_band_m_per_s:
    value: 0.2673366
    unit: m/s
    provenance: listing
    source: "OPTF, IPERF: DELTAV=6.28*SQRT(K/M)/50."
    us: {expression: DELTAV, unit: ft/s}
    note: >
      Very wide (OPTT has an extra factor 0.01). Computed with the listing mass; it does
      not follow a changed mass_kg.
  laminar_damping_N_s_per_m:
    value: 0.0
    unit: N·s/m
    provenance: assumed
    source: The system model is turbulent only (§2.3); the listing has no laminar term.
  quadratic_damping_compression_kg_per_m:
    value: 59.12368
    unit: kg/m
    provenance: listing
    source: "OPTF, DIFFUN: B/(M*(ASACT+AR)**2)+BOR/M with ASACT=AS while ż > 0"
    us: {expression: "B/(AS+AR)**2+BOR", unit: slug/ft}
    note: T_p (compression) + T_or. Table 6.1's existing T_p + T_or (the set existing_design) has no derivation from the listing.
  quadratic_damping_extension_kg_per_m:
    value: 253.6358
    unit: kg/m
    provenance: listing
    source: "OPTF, DIFFUN: ASACT=0 while ż <= 0, B/(M*AR**2)+BOR/M"
    us: {expression: "B/AR**2+BOR", unit: slug/ft}
  hydraulic_stop_damping_kg_per_m:
    value: 94.17398
    unit: kg/m
    provenance: listing
    source: "OPTF: BCONE=BOR*(AOR/ACONE)**2 (= ATUBE³·RO/(2·CD²·ACONE²))"
    us: {expression: BCONE, unit: slug/ft}
    note: Table 6.1 prints another existing T_hyd (the set existing_design); no unit factor reconciles the two.
  hydraulic_stop_travel_m:
    value: 0.21336
    unit: m
    provenance: listing
    source: "OPTF, DIFFUN: IF(ABS(Y(1)-YIN).LT..70)BBCONE=0."
    us: {expression: ".70", unit: ft}
    note: OPTF tests |z| (both directions), OPTT tests z; the frequency runs never reach it.
  air_gas_constant_J:
    value: 52.37525
    unit: J
    provenance: listing
    source: "OPTF, IPERF: MRTA=38.63"
    us: {expression: MRTA, unit: lbf*ft}
    note: OPTT and every App. III program use 58.63; OCR 3↔5 cannot be ruled out.
  air_volume_m3:
    value: 0.0004318319
    unit: m³
    provenance: listing
    source: "OPTF, IPERF: VO=0.01525"
    us: {expression: VO, unit: ft^3}
    note: Table 6.1 prints another existing V0 (see the alternatives); no conversion reproduces it.
  air_area_m2:
    value: 0.001133417
    unit: m²
    provenance: listing
    source: "OPTF, IPERF: AC=.0122 (printed ,0122)"
    us: {expression: AC, unit: ft^2}
    note: The full 1.496 in tube circle; eq. 2.46 uses A_p + A_tube (7.891e-4 m²) instead.
  atmospheric_pressure_Pa:
    value: 101352.9
    unit: Pa
    provenance: listing
    source: "OPTF, IPERF: PA=2116.8"
    us: {expression: PA, unit: lbf/ft^2}
    note: Cancels in the listing's air force, which is referred to its value at z = 0.
  max_travel_m:
    value: 0.332232
    unit: m
    provenance: listing
    source: "OPTT, CONST: PHI(5)=1.09-XMMAX (OPTF has no travel constraint)"
    us: {expression: "1.09", unit: ft}
alternatives:
  mass_kg:
    - label: text
      value: 28.8
      provenance: text
      source: §4.3 (measured from the static deflection); §2.3 gives 1/6 × (100 + 73) kg = 28.83 kg
    - label: optt
      value: 33.31217
      provenance: listing
      source: "OPTT, IPER: M=73.5/(32.2)"
      us: {expression: "73.5/(32.2)", unit: slug}
  air_gas_constant_J:
    - label: "58.63"
      value: 79.49161
      provenance: listing
      source: "OPTT, IPER: MRTA=58.63; App. III: MRT=58.63"
      us: {expression: "58.63", unit: lbf*ft}
  seal_friction_N:
    - label: table
      value: {table: "6.1", row: Fseal, column: existing}
      provenance: table
      source: Table 6.1, existing design
      note: Equals 5.5 lbf × 0.3048, a unit slip.
  air_volume_m3:
    - label: table
      value: {table: "6.1", row: V0, column: existing}
      provenance: table
      source: Table 6.1, existing design
