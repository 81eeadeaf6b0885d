name: works_shock_physical
title: Physical law of the Works Performance rear shock absorber (issue 14)
description: 'The geometry of the thesis-law set with the physical law of suspension_lib/dampers/physical.py,
  calibrated against the experimental column of Table 3.2: 3 parameters fitted on 3 experimental values
  of Table 3.2 (rows 1, 3, 4); held out rows 2, 5 (data/dampers/experiments/holdout.yaml). quasi-static
  mid-stroke ΔF in the fit; valve dynamics as the thesis''s in the comparison.'
parameters:
  piston_diameter_m:
    value: 0.0381
    unit: m
    provenance: assumed
    source: 'as works_shock: 1.5 in bore: with the 16 mm rod A_p − A_r = 1.4555 in², the 1.453 in² of
      pot 66 (A·300/582 = 0.7490, Table I.2)'
  rod_diameter_m:
    value: 0.016
    unit: m
    provenance: assumed
    source: 'as works_shock: 16 mm rod (see piston_diameter_m)'
  orifice_1_area_m2:
    value: 7.23797e-06
    unit: m²
    provenance: calibrated
    source: 'experiments.py: 3 parameters fitted on 3 experimental values of Table 3.2 (rows 1, 3, 4);
      held out rows 2, 5 (data/dampers/experiments/holdout.yaml)'
  orifice_2_area_m2:
    value: 3.67678e-06
    unit: m²
    provenance: calibrated
    source: 'experiments.py: 3 parameters fitted on 3 experimental values of Table 3.2 (rows 1, 3, 4);
      held out rows 2, 5 (data/dampers/experiments/holdout.yaml)'
  discharge_coefficient:
    value: 0.67
    unit: '1'
    provenance: assumed
    source: 'inside 0.6–0.85, sharp-edged (about 0.61; verified: the tabulated sharp-edged orifice values
      0.60–0.66, Encyclopaedia Britannica 11th ed., ''Hydromechanics'') to short orifices (l/d 2–10, about
      0.8: Lichtarowicz, Duggins & Markland, ''Discharge coefficients for incompressible non-cavitating
      flow through long orifices'', J. Mech. Eng. Sci. 7(2), 210–219, 1965; reference verified, the 0.8
      not verified)'
  density_kg_per_m3:
    value: 880.8
    unit: kg/m³
    provenance: assumed
    source: 'as works_shock: RO = 1.709 slug/ft³ of the OPTT listing (App. II)'
  leakage_conductance_m3_per_Pa_s:
    value: 7.79e-13
    unit: m³/(Pa·s)
    provenance: assumed
    source: 'as works_shock: piston band 38.1 mm × 10 mm, 25 µm radial clearance, μ = 0.02 Pa·s: G = π
      D δ³/(12 μ ℓ)'
  valve3_orifice_diameter_m:
    value: 0.00762
    unit: m
    provenance: derived
    source: 'as works_shock: 0.3 in: the ''A'' = 45.62 of pots 31/33/34/35 (Table I.2) read as mm², π/4·7.62²
      = 45.60 mm²'
  valve3_ball_area_m2:
    value: 4.562e-05
    unit: m²
    provenance: derived
    source: 'as works_shock: pot 35, A/β = .4562 with β = 100 (Table I.2), read as 45.62 mm²'
  valve3_spring_rate_N_per_m:
    value: 785.0
    unit: N/m
    provenance: derived
    source: 'as works_shock: pots 06 (k3/12000βm = .1458 → 784.8) and 34 (300A/k3β = .1744 → 784.7), Table
      I.2, read as N/m'
  valve3_preload_m:
    value: 0.041271
    unit: m
    provenance: derived
    source: 'as works_shock: u3,i = p3min·A_v3/k3 with p3min = 300 × .3433 = 103 psi = 710.2 kPa (pot
      96, Table I.2)'
  valve3_mass_kg:
    value: 0.004486
    unit: kg
    provenance: derived
    source: 'as works_shock: pot 33, A/(200βm) = .5085 → m = 4.486e-3 (pot 31 agrees), Table I.2, read
      as kg'
  valve3_damping_N_s_per_m:
    value: 0.7506
    unit: N·s/m
    provenance: assumed
    source: 'as works_shock: damping ratio 0.2 of the ball on its spring, c = 2·0.2·√(k3 m3) (no pot decodes
      it)'
  valve4_orifice_diameter_m:
    value: 0.00762
    unit: m
    provenance: derived
    source: 'as works_shock: as valve 3 (pot 32 uses the same A)'
  valve4_ball_area_m2:
    value: 4.562e-05
    unit: m²
    provenance: derived
    source: 'as works_shock: as valve 3 (pots 32/35, Table I.2)'
  valve4_spring_rate_N_per_m:
    value: 302.0
    unit: N/m
    provenance: derived
    source: 'as works_shock: pots 10 (.5k4/4700βm = .0716 → 301.9) and 32 (300A/k4β = .4530 → 302.1),
      Table I.2, read as N/m'
  valve4_preload_m:
    value: 0.026038
    unit: m
    provenance: derived
    source: 'as works_shock: u4,i = p4min·A_v4/k4 with p4min = 300 × .0833 = 25 psi = 172.4 kPa (pot 60,
      Table I.2)'
  valve4_mass_kg:
    value: 0.004486
    unit: kg
    provenance: derived
    source: 'as works_shock: as valve 3 (pot 10 uses the same m)'
  valve4_damping_N_s_per_m:
    value: 0.4656
    unit: N·s/m
    provenance: assumed
    source: 'as works_shock: damping ratio 0.2, c = 2·0.2·√(k4 m4)'
  gas_constant_J:
    value: 25.47
    unit: J
    provenance: derived
    source: 'as works_shock: MRT = p0·V0 with p0 = 80 psi gauge = 652.9 kPa absolute at full extension
      (assumed)'
  gas_volume_m3:
    value: 3.9012e-05
    unit: m³
    provenance: derived
    source: 'as works_shock: gas column V0/A_r = 7.639 in from pot 91, (V/A − 1)/7.139 = .9300 (Table
      I.2), times A_r'
  atmospheric_pressure_Pa:
    value: 101325.0
    unit: Pa
    provenance: assumed
    source: 'as works_shock: standard atmosphere'
  rig_mean_position_m:
    value: 0.0127
    unit: m
    provenance: assumed
    source: 'as works_shock: the 25.4 mm stroke runs from full extension: z from 0 to 25.4 mm'
  seal_friction_N:
    value: 4.42306e-12
    unit: N
    provenance: calibrated
    source: 'experiments.py: 3 parameters fitted on 3 experimental values of Table 3.2 (rows 1, 3, 4);
      held out rows 2, 5 (data/dampers/experiments/holdout.yaml)'
  friction_band_m_per_s:
    value: 0.01
    unit: m/s
    provenance: assumed
    source: viscous band of the seal friction near ż = 0, the thesis's device (§2.3, ref. 84)
