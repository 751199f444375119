"""The functions an FMU exports, as the FMI standard names them (FMI 2.0 sections 2.1, 3.2, 4.2;
FMI 3.0 section 2.3), and what a binary exports, for the tests that check FMUs from outside:
tests/fmi/fmu_test.py (vmsim's exported models) and tests/fmi/test_fmus/test_fmus_test.py (the
hand-written test FMUs)."""

import subprocess

FMI2_COMMON = (
    "GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment "
    "EnterInitializationMode ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean GetString "
    "SetReal SetInteger SetBoolean SetString GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize "
    "SerializeFMUstate DeSerializeFMUstate GetDirectionalDerivative").split()
FMI2_ME = ("EnterEventMode NewDiscreteStates EnterContinuousTimeMode CompletedIntegratorStep SetTime "
           "SetContinuousStates GetDerivatives GetEventIndicators GetContinuousStates "
           "GetNominalsOfContinuousStates").split()
FMI2_CS = ("SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep GetStatus GetRealStatus "
           "GetIntegerStatus GetBooleanStatus GetStringStatus").split()
_T3 = "Float32 Float64 Int8 UInt8 Int16 UInt16 Int32 UInt32 Int64 UInt64 Boolean String Binary Clock".split()
# FMI 3.0: every function, whatever interfaces the FMU offers.
FMI3 = ("GetVersion SetDebugLogging InstantiateModelExchange InstantiateCoSimulation "
        "InstantiateScheduledExecution FreeInstance EnterInitializationMode ExitInitializationMode EnterEventMode "
        "Terminate Reset GetNumberOfVariableDependencies GetVariableDependencies GetFMUState SetFMUState "
        "FreeFMUState SerializedFMUStateSize SerializeFMUState DeserializeFMUState GetDirectionalDerivative "
        "GetAdjointDerivative EnterConfigurationMode ExitConfigurationMode GetIntervalDecimal "
        "GetIntervalFraction GetShiftDecimal GetShiftFraction SetIntervalDecimal SetIntervalFraction "
        "SetShiftDecimal SetShiftFraction EvaluateDiscreteStates UpdateDiscreteStates "
        # Model Exchange
        "EnterContinuousTimeMode CompletedIntegratorStep SetTime SetContinuousStates "
        "GetContinuousStateDerivatives GetEventIndicators GetContinuousStates GetNominalsOfContinuousStates "
        "GetNumberOfEventIndicators GetNumberOfContinuousStates "
        # Co-Simulation and Scheduled Execution
        "EnterStepMode GetOutputDerivatives DoStep ActivateModelPartition").split() + \
    [f"{w}{t}" for w in ("Get", "Set") for t in _T3]


def required(version, model_exchange=True, co_simulation=True):
    """The names an FMU of FMI `version` (2 or 3) must export for the interfaces it offers: 44 for
    FMI 2.0 with both interfaces, 35 with Model Exchange alone, 34 with Co-Simulation alone; 75 for
    FMI 3.0 whatever it offers."""
    if version == 3:
        return {"fmi3" + f for f in FMI3}
    names = FMI2_COMMON + (FMI2_ME if model_exchange else []) + (FMI2_CS if co_simulation else [])
    return {"fmi2" + f for f in names}


def exported_symbols(binary):
    """The dynamic symbols a shared library defines (`nm -D --defined-only`), as {name: nm's type
    letter}, without the linker's _init and _fini. Raises RuntimeError when nm fails."""
    p = subprocess.run(["nm", "-D", "--defined-only", binary], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"nm -D --defined-only {binary} exited {p.returncode}: {p.stderr.strip()}")
    symbols = {}
    for line in p.stdout.splitlines():
        fields = line.split()
        if len(fields) >= 2 and fields[-1] not in ("_init", "_fini"):
            symbols[fields[-1]] = fields[-2]
    return symbols
