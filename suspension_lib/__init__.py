"""suspension_lib: a reproducible reimplementation of van Vliet (1983).

*Computer Aided Analysis and Design of Off-Road Motorcycle Suspensions*, PhD thesis,
Concordia University. Modules follow the thesis's model parts; all quantities are SI.
"""

__version__ = "0.1.0"
