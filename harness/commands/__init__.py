"""The harness's sub-commands (one module each) and the command line (cli.py).
The top layer: nothing imports it but harness/__main__.py."""
