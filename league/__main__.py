import sys

from league.cli import main

sys.exit(main())
