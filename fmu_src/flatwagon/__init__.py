"""FlatWagon: 44-DOF flat wagon–cargo–track model (pure Python/numba, no FMI)."""
from .parameters import PAPER_VARIANT, Parameter, ParameterError, Parameters, TABLE
from .model import TrackInput, WagonModel

__all__ = ["PAPER_VARIANT", "Parameter", "ParameterError", "Parameters", "TABLE", "TrackInput", "WagonModel"]
