#!/bin/sh
# One command: build the bench scenes against swgl and Mesa, time them, print
# the table. All options are passed to run.py (see benches/README.md).
exec python3 "$(dirname "$0")/run.py" "$@"
