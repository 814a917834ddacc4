"""The command line: one module per command over the library stages, sharing common.py."""
