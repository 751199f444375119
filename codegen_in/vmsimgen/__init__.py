"""vmsimgen: turns the symbolic models in codegen_in/ into Simulink-style C++ step functions."""

VERSION = "0.1.0"
GENERATOR = f"vmsimgen {VERSION} (codegen_in/generate.py)"

# The SymPy whose output generated/ holds: Debian 12's python3-sympy. Another version simplifies
# and orders expressions differently, so its code would differ from generated/ (the drift test).
SYMPY_SERIES = "1.11"
