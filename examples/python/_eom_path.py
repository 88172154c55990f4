"""Lets the examples run as `python3 examples/python/NAME.py` straight after
`make demo`: from the build tree when eom is not installed. (A python3
without NumPy, pyenv's for one, is handled by eom itself: it borrows Debian's.)"""
import importlib.util
import os
import sys

if importlib.util.find_spec("eom") is None:  # not installed: the build tree of `make demo`
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "python"))
import eom  # noqa: F401,E402  (before NumPy: eom finds Debian's NumPy for a python3 that has none)
