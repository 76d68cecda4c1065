"""Exception classes raised by leapo."""


class LeapoError(Exception):
    """Base class of every error leapo raises."""


class InvalidInputError(LeapoError, ValueError):
    """Bad input: wrong shape, NaN or infinite values, bad settings, unknown names."""


class SolverError(LeapoError):
    """A numerical failure inside leapo that is not the caller's input."""
