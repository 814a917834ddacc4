"""The tangible CTMC of a GSPN and what it says, one module per concern."""
