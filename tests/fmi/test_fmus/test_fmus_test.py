#!/usr/bin/python3
"""The hand-written test FMUs (tests/fmi/test_fmus) checked from outside, before any importer runs
them (ctest fmi.test_fmus.xsd):
1. NAME.fmu is a zip laid out as the standard has it: modelDescription.xml at the top, the binary in
   binaries/linux64 (FMI 2.0) or binaries/x86_64-linux (FMI 3.0), the source's resources/, no "./";
2. its modelDescription.xml validates against the standard's XSD (xmllint, tests/fmi/schema/), with
   the version, interface and modelIdentifier the build gave it and the token the binary holds;
3. the binary exports exactly the functions the standard requires of its interfaces
   (tests/support/fmi_functions.py) and nothing else;
4. loaded with ctypes: a wrong guid / instantiation token is refused through the logger (NULL), the
   right one instantiates and initialises, and the resource FMUs read resources/value.txt (42.5)
   from a file: URI (FMI 2.0, in four spellings) or a path (FMI 3.0), refusing a folder without it.

Usage: test_fmus_test.py --fmus DIR --source SRC --work DIR NAME:VERSION:me|cs ...
Exit 0 when every check holds, 1 otherwise (listing the failed checks).
"""

import argparse
import ctypes
import os
import shutil
import subprocess
import sys
import urllib.parse
import xml.etree.ElementTree as ET
import zipfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
import checks  # noqa: E402
import fmi_functions  # noqa: E402

check = checks.Checks()

# FMI 2.0's logger is variadic; the frames call it with the message as "%s" and one argument, which
# a fixed six-argument callback reads on x86-64 (integer and pointer arguments in the same registers).
LOG2 = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                        ctypes.c_char_p)
ALLOC2 = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_size_t, ctypes.c_size_t)
FREE2 = ctypes.CFUNCTYPE(None, ctypes.c_void_p)
STEP2 = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int)
LOG3 = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p)


class Callbacks2(ctypes.Structure):
    _fields_ = [("logger", LOG2), ("allocateMemory", ALLOC2), ("freeMemory", FREE2), ("stepFinished", STEP2),
                ("componentEnvironment", ctypes.c_void_p)]


class EventInfo2(ctypes.Structure):
    _fields_ = [("newDiscreteStatesNeeded", ctypes.c_int), ("terminateSimulation", ctypes.c_int),
                ("nominalsOfContinuousStatesChanged", ctypes.c_int), ("valuesOfContinuousStatesChanged", ctypes.c_int),
                ("nextEventTimeDefined", ctypes.c_int), ("nextEventTime", ctypes.c_double)]


class Messages:
    def __init__(self):
        self.lines = []
        libc = ctypes.CDLL(None)
        libc.calloc.restype = ctypes.c_void_p
        libc.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
        libc.free.argtypes = [ctypes.c_void_p]

        def log2(env, name, status, category, message, arg):
            text = arg if message == b"%s" else message
            self.lines.append(f"[{status}] {(text or b'').decode(errors='replace')}")

        def log3(env, status, category, message):
            self.lines.append(f"[{status}] {(message or b'').decode(errors='replace')}")

        self.cb2 = Callbacks2(LOG2(log2), ALLOC2(lambda n, size: libc.calloc(n, size)), FREE2(lambda p: libc.free(p)),
                              STEP2(0), None)
        self.log3 = LOG3(log3)

    def take(self):
        lines, self.lines = self.lines, []
        return lines


def resources_of(source_dir):
    d = os.path.join(source_dir, "resources")
    out = []
    for root, _, files in os.walk(d):
        out += [os.path.relpath(os.path.join(root, f), source_dir) for f in files]
    return sorted(out)


def load(binary, version):
    lib = ctypes.CDLL(binary)
    p = f"fmi{version}"
    vp, dbl, sz, i = ctypes.c_void_p, ctypes.c_double, ctypes.c_size_t, ctypes.c_int
    u32 = ctypes.POINTER(ctypes.c_uint32)
    if version == 2:
        lib.fmi2Instantiate.restype = vp
        lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, i, ctypes.c_char_p, ctypes.c_char_p,
                                        ctypes.POINTER(Callbacks2), i, i]
        for f in ("EnterInitializationMode", "ExitInitializationMode", "Terminate", "FreeInstance"):
            getattr(lib, p + f).argtypes = [vp]
        lib.fmi2SetupExperiment.argtypes = [vp, i, dbl, dbl, i, dbl]
        lib.fmi2GetReal.argtypes = [vp, u32, sz, ctypes.POINTER(dbl)]
        if hasattr(lib, "fmi2DoStep"):  # Co-Simulation
            lib.fmi2DoStep.argtypes = [vp, dbl, dbl, i]
        else:
            lib.fmi2NewDiscreteStates.argtypes = [vp, ctypes.POINTER(EventInfo2)]
            lib.fmi2EnterContinuousTimeMode.argtypes = [vp]
    else:
        b = ctypes.c_bool
        lib.fmi3InstantiateModelExchange.restype = vp
        lib.fmi3InstantiateModelExchange.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, b, b, vp,
                                                     LOG3]
        lib.fmi3InstantiateCoSimulation.restype = vp
        lib.fmi3InstantiateCoSimulation.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, b, b, b, b,
                                                    u32, sz, vp, LOG3, vp]
        for f in ("ExitInitializationMode", "Terminate", "EnterContinuousTimeMode", "FreeInstance"):
            getattr(lib, p + f).argtypes = [vp]
        lib.fmi3EnterInitializationMode.argtypes = [vp, b, dbl, dbl, b, dbl]
        lib.fmi3GetFloat64.argtypes = [vp, u32, sz, ctypes.POINTER(dbl), sz]
        lib.fmi3DoStep.argtypes = [vp, dbl, dbl, b, ctypes.POINTER(b), ctypes.POINTER(b), ctypes.POINTER(b),
                                   ctypes.POINTER(dbl)]
        lib.fmi3UpdateDiscreteStates.argtypes = [vp] + [ctypes.POINTER(b)] * 5 + [ctypes.POINTER(dbl)]
    return lib


def vrs(*v):
    return (ctypes.c_uint32 * len(v))(*v)


class Instantiate:
    """fmi2Instantiate / fmi3Instantiate{ModelExchange,CoSimulation} of one FMU with one token."""

    def __init__(self, lib, version, me, msgs):
        self.lib, self.version, self.me, self.msgs = lib, version, me, msgs

    def __call__(self, token, resources):
        if self.version == 2:
            return self.lib.fmi2Instantiate(b"probe", 0 if self.me else 1, token.encode(),
                                            resources.encode() if resources is not None else None,
                                            ctypes.byref(self.msgs.cb2), 0, 0)
        r = resources.encode() if resources is not None else None
        if self.me:
            return self.lib.fmi3InstantiateModelExchange(b"probe", token.encode(), r, False, False, None,
                                                         self.msgs.log3)
        return self.lib.fmi3InstantiateCoSimulation(b"probe", token.encode(), r, False, False, False, False, None, 0,
                                                    None, self.msgs.log3, None)

    def free(self, c):
        getattr(self.lib, f"fmi{self.version}FreeInstance")(c)


def run_through(lib, version, me, c):
    """Initialisation and one step (CS) or one event iteration and a derivative (ME); True when every
    call returns OK."""
    ok = []
    if version == 2:
        ok.append(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0))
        ok.append(lib.fmi2EnterInitializationMode(c))
        ok.append(lib.fmi2ExitInitializationMode(c))
        if me:
            info = EventInfo2()
            ok.append(lib.fmi2NewDiscreteStates(c, ctypes.byref(info)))
            ok.append(lib.fmi2EnterContinuousTimeMode(c))
        else:
            ok.append(lib.fmi2DoStep(c, 0.0, 0.01, 1))
        ok.append(lib.fmi2Terminate(c))
    else:
        b = [ctypes.c_bool() for _ in range(5)]
        t = ctypes.c_double()
        ok.append(lib.fmi3EnterInitializationMode(c, False, 0.0, 0.0, False, 0.0))
        ok.append(lib.fmi3ExitInitializationMode(c))
        if me:
            ok.append(lib.fmi3UpdateDiscreteStates(c, *[ctypes.byref(x) for x in b], ctypes.byref(t)))
            ok.append(lib.fmi3EnterContinuousTimeMode(c))
        else:
            ok.append(lib.fmi3DoStep(c, 0.0, 0.01, True, *[ctypes.byref(x) for x in b[:3]], ctypes.byref(t)))
        ok.append(lib.fmi3Terminate(c))
    return all(s == 0 for s in ok), ok


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--fmus", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("entries", nargs="+", help="NAME:VERSION:me|cs")
    a = p.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    msgs = Messages()
    for entry in a.entries:
        name, version, iface = entry.split(":")
        version = int(version)
        me = iface == "me"
        fmu = os.path.join(a.fmus, f"{name}.fmu")
        src = os.path.join(a.source, "tests", "fmi", "test_fmus", name)
        platform = "linux64" if version == 2 else "x86_64-linux"
        binary_entry = f"binaries/{platform}/{name}.so"
        want = sorted(["modelDescription.xml", binary_entry] + resources_of(src))
        try:
            with zipfile.ZipFile(fmu) as z:
                names = z.namelist()
                d = os.path.join(a.work, name)
                z.extractall(d)
        except (OSError, zipfile.BadZipFile) as e:
            check(f"{name}: {fmu} is a zip", False, e)
            continue
        files = sorted(n for n in names if not n.endswith("/"))
        check(f"{name}: the zip holds {', '.join(want)}, no './'", files == want
              and not any(n.startswith(("./", "/")) for n in names), names)

        xsd = os.path.join(a.source, "tests", "fmi", "schema", f"{version}.0", f"fmi{version}ModelDescription.xsd")
        md = os.path.join(d, "modelDescription.xml")
        x = subprocess.run(["xmllint", "--noout", "--schema", xsd, md], capture_output=True, text=True)
        check(f"{name}: modelDescription.xml validates against the FMI {version}.0 XSD", x.returncode == 0,
              x.stderr.strip())
        root = ET.parse(md).getroot()
        token = root.get("guid" if version == 2 else "instantiationToken", "")
        element = "ModelExchange" if me else "CoSimulation"
        other = root.find("CoSimulation" if me else "ModelExchange")
        check(f"{name}: FMI {version}.0, {element} alone, modelIdentifier {name}",
              root.get("fmiVersion") == f"{version}.0" and other is None
              and root.find(element) is not None and root.find(element).get("modelIdentifier") == name,
              (root.get("fmiVersion"), [e.tag for e in root]))
        binary = os.path.join(d, binary_entry)
        with open(binary, "rb") as f:
            check(f"{name}: the binary holds the description's token {token}", token and token.encode() in f.read())

        try:
            symbols = fmi_functions.exported_symbols(binary)
        except RuntimeError as e:
            symbols = {}
            check(f"{name}: nm reads the binary", False, e)
        required = fmi_functions.required(version, model_exchange=me, co_simulation=not me)
        exported = set(symbols)
        check(f"{name}: the binary exports exactly the {len(required)} functions FMI {version}.0 requires of "
              f"{element}, all of them functions", exported == required
              and all(t == "T" for t in symbols.values()),
              f"missing {sorted(required - exported)}, extra {sorted(exported - required)}, "
              f"not functions {sorted(s for s, t in symbols.items() if t != 'T')}")

        lib = load(binary, version)
        inst = Instantiate(lib, version, me, msgs)
        resdir = os.path.join(d, "resources")
        location = ("file://" + urllib.parse.quote(resdir)) if version == 2 else resdir + "/"
        msgs.take()
        c = inst("{not this FMU}", location)
        logged = msgs.take()
        check(f"{name}: a wrong token is refused (NULL) through the logger", not c and any(
            "{not this FMU}" in m and m.startswith("[3]") for m in logged), logged)
        if c:
            inst.free(c)
        c = inst(token, location)
        check(f"{name}: the right token instantiates", c, msgs.take())
        if c:
            ok, statuses = run_through(lib, version, me, c)
            check(f"{name}: initialisation and one {'event iteration' if me else 'step'} return OK", ok,
                  (statuses, msgs.take()))
            inst.free(c)

        if name.startswith("resource"):
            spaced = os.path.join(a.work, f"{name} with space", "resources")  # percent-encoded in a URI
            shutil.copytree(resdir, spaced)
            spellings = [location]
            if version == 2:
                spellings += ["file:" + urllib.parse.quote(resdir) + "/",
                              "file://localhost" + urllib.parse.quote(resdir), "file://" + urllib.parse.quote(spaced)]
            else:
                spellings += [spaced + "/"]
            for where in spellings:
                c = inst(token, where)
                value = ctypes.c_double(float("nan"))
                if c:
                    if version == 2:
                        lib.fmi2GetReal(c, vrs(1), 1, ctypes.byref(value))
                    else:
                        lib.fmi3GetFloat64(c, vrs(1), 1, ctypes.byref(value), 1)
                    inst.free(c)
                check(f"{name}: value = 42.5 from resources/value.txt at {where}", value.value == 42.5,
                      (value.value, msgs.take()))
            empty = os.path.join(a.work, f"{name}_no_resources")
            os.makedirs(empty, exist_ok=True)
            c = inst(token, ("file://" + empty) if version == 2 else empty + "/")
            logged = msgs.take()
            check(f"{name}: a resource folder without value.txt is refused through the logger, naming the file",
                  not c and any("value.txt" in m and m.startswith("[3]") for m in logged), logged)
            if c:
                inst.free(c)

    return check.verdict()


if __name__ == "__main__":
    sys.exit(main())
