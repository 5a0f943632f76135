import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture
def scenario():
    """A scenario file of the repository by its path under scenarios/."""
    return lambda name: os.path.join(ROOT, "scenarios", name)


@pytest.fixture
def root():
    return ROOT


def pytest_report_header(config):
    import hrisim
    return "hrisim module: %s" % os.path.dirname(hrisim.__file__)
