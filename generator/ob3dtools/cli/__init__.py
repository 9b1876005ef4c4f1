"""The ``ob3d`` command: its argument parser and commands (main.py), and the
input and output rules every command shares (cliio.py)."""
