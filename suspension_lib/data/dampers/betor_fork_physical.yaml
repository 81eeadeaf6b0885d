name: betor_fork_physical
title: Physical law of the 35 mm Betor front fork leg (issue 14)
description: 'The geometry of the thesis-law set with the physical law of suspension_lib/dampers/physical.py,
  calibrated against the experimental column of Table 3.1: 4 parameters fitted on 5 experimental values
  of Table 3.1 (rows 1, 3, 4, 5, 6); held out rows 2, 7 (data/dampers/holdout.yaml). ring radial clearance
  124.76 µm; C_d = 0.7, Re_c annulus 2300, orifice 10 fixed (literature).'
parameters:
  bore_diameter_m:
    value: 0.029
    unit: m
    provenance: assumed
    source: 'as betor_fork: 35 mm stanchion (Table 2.1) with a 3 mm wall, like the Marzocchi''s 38.0/32.0
      mm tube (App. II ATUBE)'
  rod_diameter_m:
    value: 0.019
    unit: m
    provenance: assumed
    source: 'as betor_fork: Marzocchi damper rod DDAMP = 0.825 in = 20.96 mm (App. II) scaled by 35/38'
  path1_outer_radius_m:
    value: 0.00962476
    unit: m
    provenance: calibrated
    source: 'experiments.py: 4 parameters fitted on 5 experimental values of Table 3.1 (rows 1, 3, 4,
      5, 6); held out rows 2, 7 (data/dampers/holdout.yaml)'
  path1_inner_radius_m:
    value: 0.0095
    unit: m
    provenance: derived
    source: 'as betor_fork: damper-rod radius: path 1 runs between the ring bore and the rod, as the Marzocchi''s
      AR = π/4 (DIRING² − DDAMP²) (App. II)'
  path2_outer_radius_m:
    value: 0.0137
    unit: m
    provenance: assumed
    source: 'as betor_fork: slider bore: Marzocchi DISLID = 1.175 in = 29.85 mm (App. II) scaled by 35/38,
      halved'
  path2_inner_radius_m:
    value: 0.0135752
    unit: m
    provenance: calibrated
    source: 'experiments.py: 4 parameters fitted on 5 experimental values of Table 3.1 (rows 1, 3, 4,
      5, 6); held out rows 2, 7 (data/dampers/holdout.yaml)'
  ring_length_m:
    value: 0.0015
    unit: m
    provenance: assumed
    source: 'as betor_fork: thin floating valve ring; with the fitted clearance ℓ/δ ≈ 26, the order of
      the thesis''s ''aspect ratio 50:1'' (§2.2.1)'
  viscosity_Pa_s:
    value: 0.0087
    unit: Pa·s
    provenance: assumed
    source: 'as betor_fork: light fork oil, ν ≈ 10 mm²/s at the test temperature (SAE 5 grade near 40
      °C), μ = ρν'
  density_kg_per_m3:
    value: 880.8
    unit: kg/m³
    provenance: assumed
    source: 'as betor_fork: OPTT listing RO = 1.709 slug/ft³ = 880.8 kg/m³ (the Marzocchi model''s oil,
      App. II)'
  discharge_coefficient:
    value: 0.7
    unit: '1'
    provenance: assumed
    source: 'inside 0.6–0.85, sharp-edged (about 0.61; verified: the tabulated sharp-edged orifice values
      0.60–0.66, Encyclopaedia Britannica 11th ed., ''Hydromechanics'') to short orifices (l/d 2–10, about
      0.8: Lichtarowicz, Duggins & Markland, ''Discharge coefficients for incompressible non-cavitating
      flow through long orifices'', J. Mech. Eng. Sci. 7(2), 210–219, 1965; reference verified, the 0.8
      not verified)'
  rod_orifice_1_area_m2:
    value: 1.0e-08
    unit: m²
    provenance: calibrated
    source: 'experiments.py: 4 parameters fitted on 5 experimental values of Table 3.1 (rows 1, 3, 4,
      5, 6); held out rows 2, 7 (data/dampers/holdout.yaml)'
  rod_orifice_2_area_m2:
    value: 1.0e-08
    unit: m²
    provenance: calibrated
    source: 'experiments.py: 4 parameters fitted on 5 experimental values of Table 3.1 (rows 1, 3, 4,
      5, 6); held out rows 2, 7 (data/dampers/holdout.yaml)'
  rod_orifice_3_area_m2:
    value: 1.0e-08
    unit: m²
    provenance: calibrated
    source: 'experiments.py: 4 parameters fitted on 5 experimental values of Table 3.1 (rows 1, 3, 4,
      5, 6); held out rows 2, 7 (data/dampers/holdout.yaml)'
  orifice_location_1_m:
    value: 0.06
    unit: m
    provenance: assumed
    source: 'as betor_fork: Z1 below the rig''s mean position, so that two damper-rod orifices are above
      the piston in normal operation (§2.2.1, Fig. 2.5)'
  orifice_location_2_m:
    value: 0.13
    unit: m
    provenance: assumed
    source: 'as betor_fork: Z2 above the largest mid-stroke excursion of Table 3.1 (101.5 + 25.4 mm)'
  orifice_location_3_m:
    value: 0.18
    unit: m
    provenance: assumed
    source: 'as betor_fork: Z3 within the 203 mm Betor travel (Table 2.1)'
  reynolds_critical:
    value: 169.943
    unit: '1'
    provenance: calibrated
    source: 'as betor_fork: calibrate.py: scipy.optimize.least_squares, fitted on Table 3.1 rows 1, 3,
      4, 6, 7 (ΔF^C); held out rows 2, 5'
    note: the thesis's switch; not used by the physical law
  air_gas_constant_J:
    value: 18.159
    unit: J
    provenance: derived
    source: 'as betor_fork: MRT = p0·V0 with p0 = 151.325 kPa absolute (0.5 bar air assist, assumed) at
      full extension'
  air_volume_m3:
    value: 0.00012
    unit: m³
    provenance: assumed
    source: 'as betor_fork: ≈ 180 mm air column in the 29 mm tube: π/4·0.029²·0.18 = 1.19e-4 m³'
  atmospheric_pressure_Pa:
    value: 101325.0
    unit: Pa
    provenance: assumed
    source: 'as betor_fork: standard atmosphere'
  rig_mean_position_m:
    value: 0.1015
    unit: m
    provenance: assumed
    source: 'as betor_fork: the rig strokes about mid-travel, half the 203 mm Betor travel (Table 2.1)'
  annulus_reynolds_critical:
    value: 2300.0
    unit: '1'
    provenance: assumed
    source: '2300 inside 2000–3000. Pipes: about 2000–2300 (Reynolds 1883, lower critical value about
      2050; reported 1760–2320; verified). Concentric annuli by radius ratio: Dou, Khoo & Tsai, ''Determining
      the critical condition for turbulent transition in a full-developed annulus flow'', J. Petroleum
      Sci. Eng. 71, 2010 (reference verified, its values not read); Hanks & Bonner, ''Transitional flow
      phenomena in concentric annuli'', Ind. Eng. Chem. Fundam., 1971 (not verified). The 2000–3000 range
      for annuli is not verified'
    note: 'On the rig the gap Reynolds number stays below 610 even if one annulus carried all the flow
      of the fastest row (0.48 m/s): the annuli stay laminar, and the thesis''s fitted switch at 170 has
      no counterpart in the literature.'
  orifice_reynolds_critical:
    value: 10.0
    unit: '1'
    provenance: assumed
    source: '10 inside 5–20: the laminar orifice law C_d = δ√Re, δ ≈ 0.2, meets the turbulent C_d ≈ 0.61
      at Re ≈ (0.61/0.2)² ≈ 9 (Merritt, ''Hydraulic Control Systems'', Wiley 1967, after Wuest 1954)'
  seal_friction_N:
    value: 112.281
    unit: N
    provenance: calibrated
    source: 'experiments.py: 4 parameters fitted on 5 experimental values of Table 3.1 (rows 1, 3, 4,
      5, 6); held out rows 2, 7 (data/dampers/holdout.yaml)'
  friction_band_m_per_s:
    value: 0.0817516
    unit: m/s
    provenance: calibrated
    source: 'experiments.py: 4 parameters fitted on 5 experimental values of Table 3.1 (rows 1, 3, 4,
      5, 6); held out rows 2, 7 (data/dampers/holdout.yaml)'
