"""Lets the examples run as `python3 examples/python/NAME.py` straight after
`make demo`: under Debian's python3 when the python3 on the PATH has no NumPy
(pyenv, a bare virtualenv), and from the build tree when eom is not installed."""
import os
import sys

try:
    import numpy  # noqa: F401
except ImportError:
    debian = "/usr/bin/python3"
    if os.path.exists(debian) and os.path.realpath(sys.executable) != os.path.realpath(debian):
        print(f"{sys.executable} has no NumPy: running with Debian's {debian}", file=sys.stderr)
        os.execv(debian, [debian, *sys.argv])
    raise

try:
    import eom  # noqa: F401
except ImportError:  # not installed: the build tree of `make demo`
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "python"))
