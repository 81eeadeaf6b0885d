"""``python -m suspension_lib.cli``."""

from suspension_lib.cli.main import console_main

console_main()
