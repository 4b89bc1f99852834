"""Errors the `legged` command turns into one line on stderr and exit code 2."""


class CliError(Exception):
    """A user error: printed as one line on stderr, exit code 2, no traceback."""
