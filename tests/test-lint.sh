#!/bin/bash
[ -n "${BASH_VERSION:-}" ] || exec bash "$0" "$@" # run by sh: this is a bash script
# `make lint` as part of `make test`: the tree stays clean.
exec bash tests/lint.sh
