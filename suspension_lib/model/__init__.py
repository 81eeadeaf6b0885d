"""The system model: force laws (the one home of the equations), the compiled engine, harmonic
and transient responses.

Importing this package loads nothing compiled: the command line reads :data:`MODELS` from
here to build its parser without importing numba.
"""

MODELS: tuple[str, ...] = ("listing", "physical", "physical-2dof")
"""The models: the listing's (default), the physical one mass, the physical two masses
(:mod:`suspension_lib.model.physical`)."""
