"""Loggers for the tests' FMU instances that stay valid for the whole process.

FMI 2.0's logger is variadic, which a ctypes callback cannot receive, so FMPy
wraps a Python logger in a C proxy (`fmpy.logging.addLoggerProxy`): the proxy
puts its own formatting function into the callbacks and keeps the Python
logger in one process-wide pointer, which every wrapped callbacks struct
shares, FMPy's default callbacks included. A test that registers a logger of
its own and lets it be freed leaves that pointer dangling, and the next
message of any instance (every refused call logs one) calls into the freed
ctypes thunk: the SIGSEGV in ctypes' _CallPythonObject under FMPy's
logMessage under fmi2DeSerializeFMUstate, in whichever test came after.

So the tests give the proxy only `_FORWARD`, which is never freed, and route
by componentEnvironment: each `Capture` has its own, and messages of any
other environment (FMPy's default callbacks pass NULL) are printed as FMPy's
own logger prints them.
"""

import ctypes
import itertools
import weakref
from collections import namedtuple
from ctypes import byref, c_void_p

from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
from fmpy.logging import addLoggerProxy

Message = namedtuple("Message", "environment instance status category text")

_captures = weakref.WeakValueDictionary()  # componentEnvironment -> Capture
_environments = itertools.count(0xC0FFEE)


def _forward(environment, instance, status, category, message):
    capture = _captures.get(environment)
    if capture is None:
        printLogMessage(environment, instance, status, category, message)
    else:
        capture.messages.append(Message(environment, instance.decode(), status, category.decode(), message.decode()))


#: The only Python logger the tests hand to FMPy's proxy; it lives as long as
#: this module, that is the process.
_FORWARD = fmi2CallbackLoggerTYPE(_forward)


class Capture:
    """Callbacks for one or more instances whose messages collect in
    `messages` (`Message` records) in the order the FMU logs them."""

    def __init__(self):
        self.messages = []
        self.environment = next(_environments)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = _FORWARD
        self.callbacks.componentEnvironment = c_void_p(self.environment)
        # Points the proxy (back) at _FORWARD, whatever registered last (FMPy
        # itself, the Dask worker's logger), and puts the proxy's formatting
        # function into these callbacks.
        addLoggerProxy(byref(self.callbacks))
        _captures[self.environment] = self

    @property
    def texts(self):
        return [m.text for m in self.messages]

    def pointer(self):
        """The callbacks as the `functions` argument of a raw fmi2Instantiate."""
        return ctypes.cast(byref(self.callbacks), c_void_p)
