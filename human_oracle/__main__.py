"""``python -m human_oracle`` is ``python -m human_oracle.drive``."""

from human_oracle.drive import main

raise SystemExit(main())
