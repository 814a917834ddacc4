import sys

# Ctrl-C while the command modules are still being imported ends the run the way
# it does later on: one line and status 130, not a traceback.
try:
    from gkdsl.cli.main import main
except KeyboardInterrupt:
    print("gkdsl: interrupted", file=sys.stderr)
    sys.exit(130)

sys.exit(main())
