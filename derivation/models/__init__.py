"""Vehicle models declared as energies; each module defines MODEL."""

from . import half_car, moving_force

MODELS = (half_car.MODEL, moving_force.MODEL)
