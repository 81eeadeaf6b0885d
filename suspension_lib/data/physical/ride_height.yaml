name: ride_height
title: Ride-height constraints of the physical model's design problems
description: >
  The constraints a design must meet in the physical model's optimizations (chapter 8),
  beside the thesis's own (CONST): the static sag with the rider within a band of the
  travel, and no bottom-out on the time-domain design velocities (the listing's velocity
  steps, up to the largest the thesis uses, 6 m/s). The listing model has no gravity, so
  neither constraint can be stated there; without them an optimizer may remove the
  suspension (chapter 6's frequency-domain optimum, issue 13).
parameters:
  sag_min_percent:
    value: 25.0
    unit: "%"
    provenance: assumed
    source: >
      P. Thede and L. Parks, Race Tech's Motorcycle Suspension Bible, Motorbooks, 2010
      (the source data/limits/plausible_ranges.yaml cites): the static sag with the rider
      aboard (race sag) of a full-size off-road fork is 1/4 to 1/3 of the travel.
    reason: >
      Less sag tops the fork out on every hole (no extension travel left below the
      equilibrium) and rides high.
  sag_max_percent:
    value: 35.0
    unit: "%"
    provenance: assumed
    source: >
      Thede & Parks (2010), as above: 1/3 of the travel, rounded up to 35 % as the usual
      setup tolerance of the band (issue 13 states 25-35 %).
    reason: >
      More sag leaves too little compression travel above the equilibrium for the landings
      and rides low.
