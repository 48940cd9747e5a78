"""Fixtures shared by tests/python: the FMUs (built when missing; HGR_FMU=path selects
another rotor FMU) and the rotor FMU unpacked once per session. Run from the repository
root as `.venv/bin/python -m pytest tests/python`, which puts the root on sys.path for
`import fmu_scripts`."""

import pytest

from fmu_scripts.hgr.fmu import Unpacked, motor_fmu, rotor_fmu


@pytest.fixture(scope="session")
def fmu_path():
    """Path of the rotor FMU (str)."""
    return str(rotor_fmu())


@pytest.fixture(scope="session")
def motor_path():
    """Path of the DC motor FMU (str)."""
    return str(motor_fmu())


@pytest.fixture(scope="session")
def unpacked(fmu_path):
    """The rotor FMU extracted once: .dir, .md (model description), .vr (value references)."""
    with Unpacked(fmu_path) as u:
        yield u
