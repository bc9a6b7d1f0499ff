"""The error every layer raises for bad input or a failed code."""


class HarnessError(Exception):
    """Bad input or a failed code, with a message fit for the user."""
