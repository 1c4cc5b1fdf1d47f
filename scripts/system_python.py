"""Debian's python3-numpy and python3-matplotlib import in /usr/bin/python3, not necessarily in the
Python first on PATH (a pyenv one, say): the scripts that need them re-run themselves there."""
import os
import sys

SYSTEM_PYTHON = "/usr/bin/python3"


def rerun_with_system_python(modules):
    """Re-runs the calling script with /usr/bin/python3 when one of `modules` cannot be imported here
    and that Python is another one; returns when every module imports (or there is nothing to try)."""
    try:
        for module in modules:
            __import__(module)
    except ImportError:
        if (os.path.exists(SYSTEM_PYTHON) and os.path.realpath(sys.executable) != os.path.realpath(SYSTEM_PYTHON) and
                not os.environ.get("PENNER_RERUN_WITH_SYSTEM_PYTHON")):
            os.environ["PENNER_RERUN_WITH_SYSTEM_PYTHON"] = "1"
            os.execv(SYSTEM_PYTHON, [SYSTEM_PYTHON, os.path.abspath(sys.argv[0])] + sys.argv[1:])
