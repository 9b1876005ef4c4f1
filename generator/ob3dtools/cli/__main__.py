"""``python -m ob3dtools.cli``: the ``ob3d`` command without its entry-point script."""

from ob3dtools.cli.main import main

raise SystemExit(main())
