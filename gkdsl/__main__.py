import sys

from gkdsl.cli import main

sys.exit(main())
