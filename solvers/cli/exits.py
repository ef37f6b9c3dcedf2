"""The ``advcoord`` exit statuses (see :mod:`solvers.cli`)."""

__all__ = ["EXIT_FAILED", "EXIT_INVALID", "EXIT_NOT_PROVEN"]

EXIT_FAILED = 1  # a sweep or job that did not finish (failed or cancelled)
EXIT_INVALID = 2  # bad input: the message names the argument
EXIT_NOT_PROVEN = 3  # an answer that is an interval, not a proven value
