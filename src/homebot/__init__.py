"""homebot: a fast simulator of a domestic service robot for task planning research.

The heavy parts (spaCy, the web viewer, Ray) are imported lazily by the
modules that need them; importing :mod:`homebot` itself is cheap.
"""

from homebot.errors import HomebotError, InputError, UnknownNameError
from homebot.outcome import Outcome, Status

__all__ = ["HomebotError", "InputError", "Outcome", "Status", "UnknownNameError", "__version__"]

__version__ = "0.1.0"
