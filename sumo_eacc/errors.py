"""The one exception type the CLI turns into a one-line error and a non-zero exit."""


class InputError(Exception):
    """Bad user input: missing/malformed file, unknown id, impossible parameter.

    The message must be one line and say what is wrong and where.
    """


def one_line(text) -> str:
    """``text`` (an exception, a message) on one line: runs of white space become one space."""
    return " ".join(str(text).split())
