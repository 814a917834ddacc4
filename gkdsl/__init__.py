"""gkdsl: compile robot task models (.gk) into layered GSPNs, check and analyse them."""

__version__ = "0.1.0"
