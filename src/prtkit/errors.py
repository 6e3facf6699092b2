"""The one exception type for user mistakes.

`PrtkitError` subclasses `ValueError`, so API callers can catch either; the CLI turns it into a one-line
message and exit code 2 (see `prtkit.cli.main`).
"""


class PrtkitError(ValueError):
    """Bad input: a file, an argument or an array that prtkit cannot use. The message names it."""
