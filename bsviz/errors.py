"""One exception type for problems a user can fix.

The CLI turns a :class:`BsvizError` into one line on stderr and exit status 2, never a traceback.
"""


class BsvizError(ValueError):
    """A user-facing error: the message names the problem and, where possible, the fix."""
