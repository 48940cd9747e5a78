"""The FMUs: repository paths, builds, unpacking, and instances that keep the FMU's log."""

import io
import itertools
import os
import pathlib
import shutil
import subprocess
import tempfile
from ctypes import byref

from fmpy import calloc, extract, free, read_model_description, simulate_fmu
from fmpy.fmi1 import printLogMessage
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy.logging import addLoggerProxy

ROOT = pathlib.Path(__file__).resolve().parents[2]
ROTOR_FMU = ROOT / "target/fmu/HelicalGearRotor.fmu"
MOTOR_FMU = ROOT / "target/fmu/DcMotorPI.fmu"
# The FMI 3.0 FMUs of the same libraries, written beside the 2.0 ones by the same scripts.
ROTOR_FMU3 = ROOT / "target/fmu/HelicalGearRotor-fmi3.fmu"
MOTOR_FMU3 = ROOT / "target/fmu/DcMotorPI-fmi3.fmu"
STATUS = ("OK", "Warning", "Discard", "Error", "Fatal", "Pending")  # fmi2Status by value


def _build(script):
    subprocess.run(["bash", str(ROOT / "fmu_scripts" / script)], check=True,
                   stdout=subprocess.DEVNULL)


def rotor_fmu(build=False):
    """Path of the rotor FMU: $HGR_FMU when set (used as it is), else
    target/fmu/HelicalGearRotor.fmu, which fmu_scripts/build_fmu.sh builds when it is
    missing or, with build=True, brings up to date (cargo rebuilds only what changed)."""
    if os.environ.get("HGR_FMU"):
        return pathlib.Path(os.environ["HGR_FMU"])
    if build or not ROTOR_FMU.exists():
        _build("build_fmu.sh")
    return ROTOR_FMU


def motor_fmu(build=False):
    """Path of target/fmu/DcMotorPI.fmu, built by fmu_scripts/build_motor_fmu.sh when it is
    missing or, with build=True, brought up to date."""
    if build or not MOTOR_FMU.exists():
        _build("build_motor_fmu.sh")
    return MOTOR_FMU


def rotor_fmu3(build=False):
    """Path of target/fmu/HelicalGearRotor-fmi3.fmu (FMI 3.0), built by
    fmu_scripts/build_fmu.sh with the 2.0 one when it is missing or, with build=True,
    brought up to date."""
    if build or not ROTOR_FMU3.exists():
        _build("build_fmu.sh")
    return ROTOR_FMU3


def motor_fmu3(build=False):
    """Path of target/fmu/DcMotorPI-fmi3.fmu (FMI 3.0), as motor_fmu."""
    if build or not MOTOR_FMU3.exists():
        _build("build_motor_fmu.sh")
    return MOTOR_FMU3


# FMPy's native logger proxy (fmpy.logging) formats the FMU's printf-style messages and
# forwards them to ONE process-wide Python logger, the one of the last addLoggerProxy call.
# Registering a logger per instance therefore leaves the proxy pointing at a callback that
# dies with its instance, and the next FMU that logs through the proxy (fmpy's default
# callbacks included) crashes the interpreter. So the proxy is registered once, here, with
# a dispatcher that lives as long as the module and routes each message by the instance's
# componentEnvironment to its log; messages of other instances are printed as fmpy does.
_LOGS = {}  # componentEnvironment (int) -> the instance's log list


def _dispatch(env, name, status, category, message):
    log = _LOGS.get(env or 0)
    if log is None:
        printLogMessage(env, name, status, category, message)
        return
    cat = category.decode(errors="replace") if category else ""
    msg = message.decode(errors="replace") if message else ""
    log.append(f"[{STATUS[status] if 0 <= status < 6 else status}] {cat}: {msg}")


_DISPATCH = fmi2CallbackLoggerTYPE(_dispatch)
_PROXIED = fmi2CallbackFunctions()
_PROXIED.logger = _DISPATCH
addLoggerProxy(byref(_PROXIED))  # _PROXIED.logger is now the native proxy
_NEXT_ENV = itertools.count(1)


class FMU2Instance(FMU2Slave):
    """An instantiated FMU2Slave (Co-Simulation) whose log messages are collected in .log as
    "[Status] category: message"; a with block frees it at its end. (fmpy loads the FMI
    functions by the class name's prefix: it must start with FMU2.)"""

    def __init__(self, unpacked, name):
        super().__init__(guid=unpacked.md.guid, unzipDirectory=unpacked.dir,
                         modelIdentifier=unpacked.md.coSimulation.modelIdentifier,
                         instanceName=name)
        self.log = []
        self._env = next(_NEXT_ENV)
        _LOGS[self._env] = self.log
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = _PROXIED.logger
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._callbacks.componentEnvironment = self._env
        self.instantiate(callbacks=self._callbacks)

    def errors(self):
        """The messages of the log with status Discard, Error or Fatal, without the prefix."""
        return [m.split(": ", 1)[-1] for m in self.log
                if m.startswith(("[Discard]", "[Error]", "[Fatal]"))]

    def warnings(self):
        """The messages of the log with status Warning, without the prefix."""
        return [m.split(": ", 1)[-1] for m in self.log if m.startswith("[Warning]")]

    def freeInstance(self):
        super().freeInstance()
        _LOGS.pop(self._env, None)

    def __enter__(self):
        return self

    def __exit__(self, *_exc):
        self.freeInstance()


class Unpacked:
    """An FMU extracted into a fresh temporary directory (.dir) with its model description
    (.md) and value references by name (.vr); close(), or the end of a with block, removes
    the directory."""

    def __init__(self, fmu):
        """fmu: the path of a .fmu file, or its content as bytes."""
        self.dir = tempfile.mkdtemp(prefix="hgr_fmu_")
        extract(io.BytesIO(fmu) if isinstance(fmu, bytes) else fmu, self.dir)
        self.md = read_model_description(self.dir)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}

    def instance(self, name):
        """A new FMU2Instance named name."""
        return FMU2Instance(self, name)

    def simulate(self, instance, **kwargs):
        """fmpy.simulate_fmu (Co-Simulation) of instance, which stays the caller's to free;
        kwargs as simulate_fmu's (stop_time, output_interval, start_values, output, ...)."""
        return simulate_fmu(self.dir, fmi_type="CoSimulation", model_description=self.md,
                            fmu_instance=instance, **kwargs)

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *_exc):
        self.close()
