"""Domain errors of advcoord.

Every error raised on purpose by :mod:`solvers` derives from :class:`AdvcoordError`.
Bad input is :class:`InvalidInput`, which is also a :class:`ValueError` and names the
offending argument in ``field`` and at the start of its message.
"""

__all__ = ["AdvcoordError", "InvalidInput", "SolverFailure"]


class AdvcoordError(Exception):
    """Base class of all advcoord errors."""


class InvalidInput(AdvcoordError, ValueError):
    """An argument is malformed or out of range.

    ``str(err)`` reads ``"<field>: <reason>"`` so that the CLI and the HTTP layer can show
    it as it is.
    """

    def __init__(self, field: str, reason: str):
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}")


class SolverFailure(AdvcoordError):
    """A solver broke an invariant it should keep (never raised for bad input)."""
