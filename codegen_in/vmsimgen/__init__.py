"""vmsimgen: turns the symbolic models in codegen_in/ into Simulink-style C++ step functions."""

VERSION = "0.1.0"
GENERATOR = f"vmsimgen {VERSION} (codegen_in/generate.py)"
