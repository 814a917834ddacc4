"""The bottom floor: spans (where things are in the files gkdsl reads) and diagnostics."""
