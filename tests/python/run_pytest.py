"""Run one test file of tests/python with pytest (ctest's python.* tests, tests/python.cmake).

Exit status 77 (ctest: skipped) when pytest is not installed for this interpreter (Debian:
python3-pytest); otherwise pytest's. The cache provider is off so nothing is written to the source tree.
"""
import sys

try:
    import pytest
except ImportError:
    print("pytest is not installed for %s (Debian: apt-get install python3-pytest); skipped" % sys.executable)
    sys.exit(77)

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", "-rs"] + sys.argv[1:]))
